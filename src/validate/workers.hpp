// SPDX-License-Identifier: MIT
// The threads of one vac::validate() call: the calling thread and count() - 1 others,
// started once and joined when the object is destroyed.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vac::detail {

class Workers {
public:
    /// `threads` >= 1 threads in all, the caller's included.
    explicit Workers(unsigned threads);
    ~Workers();
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    unsigned count() const { return static_cast<unsigned>(threads_.size()) + 1; }

    /// Calls task(k) once for every k in [0, tasks), on any of the threads, and returns when
    /// every call has returned. Tasks are taken in increasing k. When a task throws, the
    /// tasks not yet started are skipped and the first exception is rethrown here.
    void run(std::size_t tasks, const std::function<void(std::size_t)>& task);

private:
    void stopAll();  // ends and joins the threads
    void loop();
    void drain();
    /// Waits a little, without sleeping, until pred() holds: between the steps of one layer
    /// the threads are woken many times, and waking a sleeping thread costs more than that.
    template <class Pred>
    static bool spin(Pred pred);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* task_ = nullptr;
    std::size_t tasks_ = 0;
    std::size_t next_ = 0;     // the next task to start
    std::size_t running_ = 0;  // threads inside drain()
    std::size_t generation_ = 0;
    bool stop_ = false;
    // Copies of generation_ and of "every task has returned", read without the mutex while
    // spinning (the decision is then taken again under the mutex).
    std::atomic<std::size_t> published_{0};
    std::atomic<bool> finished_{true};
    std::exception_ptr error_;
};

}  // namespace vac::detail
