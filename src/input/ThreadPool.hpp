// ThreadPool: a fixed set of worker threads started once, running one
// "parallel for" at a time (private to the input module).
//
// run(n, fn) calls fn(0) .. fn(n-1) spread over the workers and the calling
// thread and returns only when every call has returned and no worker touches
// the job any more — the join that ParallelConverter relies on. No thread is
// created per call. An exception thrown by fn is rethrown by run().
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace te::detail {

class ThreadPool {
public:
    explicit ThreadPool(int workers);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int workers() const { return static_cast<int>(m_threads.size()); }
    void run(int tasks, const std::function<void(int)>& fn);

private:
    void workerLoop();
    void drain(std::unique_lock<std::mutex>& lock);

    std::vector<std::thread> m_threads;
    std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    const std::function<void(int)>* m_job = nullptr;
    int m_tasks = 0;
    int m_next = 0;     // next task index to hand out (under m_mutex)
    int m_finished = 0; // tasks finished in this job
    int m_busy = 0;     // workers inside the current job
    std::uint64_t m_generation = 0;
    bool m_stop = false;
    std::exception_ptr m_error;
};

} // namespace te::detail
