#include "core/job_pool.h"

#include <algorithm>
#include <cstdint>

namespace ib {

JobPool::JobPool(size_t n, int threads, std::function<void(size_t)> job, std::function<void()> on_worker_exit)
    : n_(n),
      threads_(threads <= 1 ? 0 : std::min(size_t(threads), n)),
      job_(std::move(job)),
      on_worker_exit_(std::move(on_worker_exit)),
      errors_(n) {
    running_ = int(threads_);
}

void JobPool::start() {
    if (!workers_.empty()) return;
    for (size_t k = 0; k < threads_; ++k)
        workers_.emplace_back([this] {
            for (size_t j = next_++; j < n_ && !skipped(j); j = next_++) run_job(j);
            --running_;
            if (on_worker_exit_) on_worker_exit_();
        });
}

JobPool::~JobPool() { wait(); }

void JobPool::run_job(size_t j) {
    try {
        job_(j);
    } catch (...) {
        errors_[j] = std::current_exception();
        size_t first = first_failed_.load();
        while (j < first && !first_failed_.compare_exchange_weak(first, j)) {
        }
    }
}

void JobPool::wait() {
    for (std::thread& t : workers_)
        if (t.joinable()) t.join();
}

void JobPool::join() {
    if (threaded()) {
        start();
        wait();
    } else {
        for (size_t j = 0; j < n_ && !skipped(j); ++j) run_job(j);
    }
    for (const std::exception_ptr& e : errors_)
        if (e) std::rethrow_exception(e);
}

void run_jobs(size_t n, int threads, const std::function<void(size_t)>& job) { JobPool(n, threads, job).join(); }

}  // namespace ib
