// SPDX-License-Identifier: MIT
#include "validate/workers.hpp"

#include <chrono>
#include <system_error>

namespace vac::detail {

template <class Pred>
bool Workers::spin(Pred pred) {
    constexpr auto kSpin = std::chrono::microseconds(100);
    auto until = std::chrono::steady_clock::now() + kSpin;
    for (;;) {
        for (int k = 0; k < 64; ++k)
            if (pred()) return true;
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::yield();
    }
}

Workers::Workers(unsigned threads) {
    try {
        for (unsigned k = 1; k < threads; ++k) threads_.emplace_back([this] { loop(); });
    } catch (const std::system_error&) {
        // No more threads to be had: the ones started share the work (the results do not
        // depend on how many there are).
    } catch (...) {
        // std::bad_alloc: the threads started must be joined before it leaves, or their
        // destruction would terminate the program.
        stopAll();
        throw;
    }
}

Workers::~Workers() { stopAll(); }

void Workers::stopAll() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        published_.fetch_add(1, std::memory_order_release);  // ends the spinning
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void Workers::run(std::size_t tasks, const std::function<void(std::size_t)>& task) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        task_ = &task;
        tasks_ = tasks;
        next_ = 0;
        error_ = nullptr;
        finished_.store(false, std::memory_order_relaxed);
        published_.store(++generation_, std::memory_order_release);
    }
    wake_.notify_all();
    drain();
    spin([this] { return finished_.load(std::memory_order_acquire); });
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return next_ >= tasks_ && running_ == 0; });
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

// Takes tasks until none is left. A thread that arrives after the last task was taken
// returns at once.
void Workers::drain() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++running_;
    while (next_ < tasks_) {
        std::size_t k = next_++;
        const std::function<void(std::size_t)>& task = *task_;
        lock.unlock();
        std::exception_ptr failed;
        try {
            task(k);
        } catch (...) {
            failed = std::current_exception();
        }
        lock.lock();
        if (failed) {
            if (!error_) error_ = failed;
            next_ = tasks_;
        }
    }
    if (--running_ == 0 && next_ >= tasks_) {
        finished_.store(true, std::memory_order_release);
        done_.notify_all();
    }
}

void Workers::loop() {
    std::size_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        if (!stop_ && generation_ == seen) {
            lock.unlock();
            spin([&] { return published_.load(std::memory_order_acquire) != seen; });
            lock.lock();
        }
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        lock.unlock();
        drain();
        lock.lock();
    }
}

}  // namespace vac::detail
