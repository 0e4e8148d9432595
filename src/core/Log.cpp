#include <atomic>
#include <iostream>
#include <mutex>
#include <thirdeye/core/Log.hpp>

namespace te {
namespace {

std::mutex& sinkMutex() {
    static std::mutex m;
    return m;
}
LogSink& sinkRef() {
    static LogSink s;
    return s;
}
std::atomic<int> g_level{static_cast<int>(LogLevel::Info)};

} // namespace

LogSink setLogSink(LogSink sink) {
    std::lock_guard lock(sinkMutex());
    LogSink previous = std::move(sinkRef());
    sinkRef() = std::move(sink);
    return previous;
}

void setLogLevel(LogLevel level) {
    g_level = static_cast<int>(level);
}
LogLevel logLevel() {
    return static_cast<LogLevel>(g_level.load());
}

void log(LogLevel level, std::string_view message) {
    if (static_cast<int>(level) < g_level.load())
        return;
    std::lock_guard lock(sinkMutex());
    if (sinkRef()) {
        sinkRef()(level, message);
        return;
    }
    std::cerr << "thirdeye " << toString(level) << ": " << message << '\n';
}

struct LogCapture::State {
    mutable std::mutex mutex;
    std::vector<Entry> entries;
};

LogCapture::LogCapture() : m_state(new State) {
    State* st = m_state;
    m_previous = setLogSink([st](LogLevel level, std::string_view text) {
        std::lock_guard lock(st->mutex);
        st->entries.push_back({level, std::string(text)});
    });
}

LogCapture::~LogCapture() {
    setLogSink(std::move(m_previous));
    delete m_state;
}

std::vector<LogCapture::Entry> LogCapture::entries() const {
    std::lock_guard lock(m_state->mutex);
    return m_state->entries;
}

bool LogCapture::contains(std::string_view needle, LogLevel level) const {
    std::lock_guard lock(m_state->mutex);
    for (const auto& e : m_state->entries)
        if (e.level >= level && e.text.find(needle) != std::string::npos)
            return true;
    return false;
}

} // namespace te
