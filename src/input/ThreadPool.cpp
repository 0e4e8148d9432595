#include "ThreadPool.hpp"

#include <utility>

namespace te::detail {

ThreadPool::ThreadPool(int workers) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    // A build without threads (the browser's plain variant): the caller runs
    // every task itself.
    workers = 0;
#endif
    m_threads.reserve(workers > 0 ? workers : 0);
    for (int i = 0; i < workers; ++i)
        m_threads.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (auto& t : m_threads)
        t.join();
}

void ThreadPool::drain(std::unique_lock<std::mutex>& lock) {
    while (m_next < m_tasks) {
        const int task = m_next++;
        const auto* job = m_job;
        lock.unlock();
        std::exception_ptr error;
        try {
            (*job)(task);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        if (error && !m_error)
            m_error = error;
        ++m_finished;
    }
}

void ThreadPool::workerLoop() {
    std::uint64_t seen = 0;
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
        if (m_stop)
            return;
        seen = m_generation;
        ++m_busy;
        drain(lock);
        --m_busy;
        if (m_finished == m_tasks && m_busy == 0)
            m_done.notify_all();
    }
}

void ThreadPool::run(int tasks, const std::function<void(int)>& fn) {
    if (tasks <= 0)
        return;
    std::unique_lock lock(m_mutex);
    m_job = &fn;
    m_tasks = tasks;
    m_next = 0;
    m_finished = 0;
    m_error = nullptr;
    ++m_generation;
    if (!m_threads.empty() && tasks > 1)
        m_wake.notify_all();
    drain(lock);
    // Wait for every task and for every worker to leave the job, so `fn`
    // (owned by the caller) is never touched after run() returns.
    m_done.wait(lock, [&] { return m_finished == m_tasks && m_busy == 0; });
    m_job = nullptr;
    m_tasks = 0;
    m_next = 0;
    if (m_error)
        std::rethrow_exception(std::exchange(m_error, nullptr));
}

} // namespace te::detail
