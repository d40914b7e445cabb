// The one pool of worker threads: jobs 0..n-1, handed out in index order.
// A job that throws stops the jobs after it (by index; jobs already running
// finish), so the error a run reports is the same whatever the scheduling.
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace ib {

class JobPool {
public:
    // Jobs 0..n-1 of `job` on min(threads, n) workers (with threads <= 1
    // none: join() runs the jobs on the calling thread). `on_worker_exit`
    // (may be empty) runs on each worker as it ends, for a caller that waits
    // for `finished()` on a condition of its own. Nothing runs before start().
    JobPool(size_t n, int threads, std::function<void(size_t)> job, std::function<void()> on_worker_exit = {});
    // Starts the workers (once); a no-op for inline pools.
    void start();
    ~JobPool();  // joins (without rethrowing)
    JobPool(const JobPool&) = delete;
    JobPool& operator=(const JobPool&) = delete;

    // Whether the jobs run on worker threads (else in join(), inline).
    bool threaded() const { return threads_ > 0; }
    // Every worker has ended (always true for inline pools).
    bool finished() const { return running_.load() == 0; }
    // No job starts after this call (those running finish).
    void cancel() { cancelled_ = true; }
    // Whether job j is not to start (or, checked by a job, to stop early):
    // cancelled, or a job before it failed.
    bool skipped(size_t j) const { return cancelled_ || j > first_failed_.load(); }

    // Runs the jobs (inline pools) or waits for the workers, then rethrows
    // the first failing job's exception, if any.
    void join();

private:
    void run_job(size_t j);
    void wait();

    size_t n_, threads_;
    std::function<void(size_t)> job_;
    std::function<void()> on_worker_exit_;
    std::vector<std::exception_ptr> errors_;
    std::atomic<size_t> next_{0};
    std::atomic<size_t> first_failed_{SIZE_MAX};
    std::atomic<int> running_{0};
    std::atomic<bool> cancelled_{false};
    std::vector<std::thread> workers_;
};

// Runs jobs 0..n-1 on up to `threads` threads and rethrows the first failing one's exception.
void run_jobs(size_t n, int threads, const std::function<void(size_t)>& job);

}  // namespace ib
