#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/job_pool.h"

using namespace ib;

TEST_CASE("the job pool runs every job once, on workers or inline", "[core][jobs]") {
    for (int threads : {0, 1, 2, 4, 64}) {
        INFO("threads " << threads);
        std::mutex m;
        std::multiset<size_t> ran;
        std::atomic<int> exits{0};
        JobPool pool(
            20, threads,
            [&](size_t j) {
                std::lock_guard<std::mutex> lock(m);
                ran.insert(j);
            },
            [&] { ++exits; });
        CHECK(pool.threaded() == (threads > 1));
        pool.join();
        CHECK(pool.finished());
        CHECK(ran.size() == 20);
        CHECK(std::set<size_t>(ran.begin(), ran.end()).size() == 20);
        CHECK(exits == (threads > 1 ? std::min(threads, 20) : 0));
    }
}

TEST_CASE("the job pool reports the first failing job by index and starts none after it", "[core][jobs]") {
    for (int threads : {1, 3}) {
        INFO("threads " << threads);
        std::atomic<int> after{0};
        JobPool* self = nullptr;
        JobPool pool(100, threads, [&](size_t j) {
            if (j == 7 || j == 9) throw std::runtime_error("job " + std::to_string(j));
            // Jobs fetched while job 7 is still throwing (other workers) may
            // run; they hold their worker until the failure is recorded (at
            // most 10 s), so that no worker can reach job 41 before it is.
            if (j > 7 && j <= 40) {
                const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
                while (!self->skipped(41) && std::chrono::steady_clock::now() < deadline)
                    std::this_thread::sleep_for(std::chrono::microseconds(50));
            }
            if (j > 40) ++after;  // after the failure was recorded: never started
        });
        self = &pool;
        try {
            pool.join();
            FAIL("no error");
        } catch (const std::runtime_error& e) {
            CHECK(std::string(e.what()) == "job 7");
        }
        CHECK(pool.skipped(8));
        CHECK_FALSE(pool.skipped(6));
        CHECK(after == 0);
    }
}

TEST_CASE("a cancelled pool starts no further job", "[core][jobs]") {
    std::atomic<int> ran{0};
    JobPool* self = nullptr;
    JobPool pool(50, 1, [&](size_t j) {
        ++ran;
        if (j == 4) self->cancel();
    });
    self = &pool;
    pool.join();
    CHECK(ran == 5);
    CHECK(pool.skipped(0));
    run_jobs(0, 4, [](size_t) { throw std::logic_error("no job to run"); });
}
