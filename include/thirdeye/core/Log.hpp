// Log: levelled messages (debug, info, warning, error) to stderr by default.
//
// Warnings are part of the contract in several places (a camera model from a
// field of view instead of a calibration, a skipped image), so tests capture
// them: install a sink with LogCapture or setLogSink(). The sink is the one
// process-wide setting ThirdEye keeps, as every logging library does; it is
// guarded by a mutex so any thread may log.
//
//   te::logWarning("tracker: no calibration file, using a 60 degree field of view");
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <thirdeye/core/EnumNames.hpp>
#include <vector>

namespace te {

enum class LogLevel { Debug = 0, Info = 1, Warning = 2, Error = 3 };

using LogSink = std::function<void(LogLevel, std::string_view)>;

/// Replaces the sink and returns the previous one. An empty sink restores stderr.
LogSink setLogSink(LogSink sink);
/// Messages below this level are dropped (default Info).
void setLogLevel(LogLevel level);
LogLevel logLevel();

void log(LogLevel level, std::string_view message);
inline void logDebug(std::string_view m) {
    log(LogLevel::Debug, m);
}
inline void logInfo(std::string_view m) {
    log(LogLevel::Info, m);
}
inline void logWarning(std::string_view m) {
    log(LogLevel::Warning, m);
}
inline void logError(std::string_view m) {
    log(LogLevel::Error, m);
}

template <>
struct EnumNames<LogLevel> {
    static constexpr const char* kind = "log level";
    static constexpr EnumName<LogLevel> table[] = {{LogLevel::Debug, "debug"},
                                                   {LogLevel::Info, "info"},
                                                   {LogLevel::Warning, "warning"},
                                                   {LogLevel::Error, "error"}};
};

/// RAII capture of every message while it lives (for tests and the UI).
class LogCapture {
public:
    LogCapture();
    ~LogCapture();
    LogCapture(const LogCapture&) = delete;
    LogCapture& operator=(const LogCapture&) = delete;

    /// One message captured.
    struct Entry {
        LogLevel level;   ///< its level
        std::string text; ///< as logged, without the "thirdeye info: " prefix
    };
    std::vector<Entry> entries() const; ///< the messages so far, in order
    /// True when some message at `level` or above contains `needle`.
    bool contains(std::string_view needle, LogLevel level = LogLevel::Debug) const;

private:
    struct State;
    State* m_state;
    LogSink m_previous;
};

} // namespace te
