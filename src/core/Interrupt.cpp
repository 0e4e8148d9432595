#include <csignal>
#include <thirdeye/core/Interrupt.hpp>

namespace te {

namespace {

std::atomic<bool> g_flag{false};
std::atomic<int> g_signal{0};
int g_depth = 0; // scopes open (the main thread's; the handler never reads it)
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

extern "C" void onInterruptSignal(int sig) {
    g_signal.store(sig, std::memory_order_relaxed);
    g_flag.store(true, std::memory_order_relaxed);
}

} // namespace

InterruptScope::InterruptScope() {
    if (g_depth++ == 0) { // an inner scope keeps a signal that already came
        g_flag = false;
        g_signal = 0;
    }
    m_previousInt = std::signal(SIGINT, onInterruptSignal);
    m_previousTerm = std::signal(SIGTERM, onInterruptSignal);
}

InterruptScope::~InterruptScope() {
    if (--g_depth == 0) { // outside every scope nothing is interrupted
        g_flag = false;
        g_signal = 0;
    }
    std::signal(SIGINT, m_previousInt);
    std::signal(SIGTERM, m_previousTerm);
}

const std::atomic<bool>& interruptFlag() {
    return g_flag;
}

bool interruptRequested() {
    return g_flag.load(std::memory_order_relaxed);
}

int interruptSignal() {
    return g_signal.load(std::memory_order_relaxed);
}

void requestInterrupt(int signal) {
    onInterruptSignal(signal);
}

void checkInterrupted(std::string_view doing) {
    if (!g_flag.load(std::memory_order_relaxed))
        return;
    const int sig = g_signal.load(std::memory_order_relaxed);
    const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
    throw Interrupted(sig, "interrupted (" + std::string(name) + ") while " + std::string(doing));
}

} // namespace te
