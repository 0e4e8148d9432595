// Interrupt: SIGINT and SIGTERM as a process-wide flag that long work polls,
// so that every stage of a command stops promptly and cleanly (its temporary
// files removed, no output published) instead of either dying mid-write or
// ignoring the signal until a loader returns.
//
// A signal handler may only touch lock-free atomics, so the flag is the one
// piece of process-wide state here. A program installs the handlers for as
// long as it polls (InterruptScope); loaders call checkInterrupted() between
// bounded chunks of work, which throws te::Interrupted once a signal came.
// The command-line programs print its message and exit with 128 + the
// signal's number (130 for SIGINT, 143 for SIGTERM), the shell's convention.
// A frame loop may instead stop at the next frame and finish what it wrote
// (`thirdeye run`, `thirdeye track`): interruptRequested() tells it.
//
//   te::InterruptScope scope;                 // SIGINT/SIGTERM set the flag
//   for (std::size_t i = 0; i < n; ++i) {
//       if (i % 4096 == 0) te::checkInterrupted("loading model 'x.obj'");
//       ...
//   }
//   // te::Interrupted: "interrupted (SIGTERM) while loading model 'x.obj'"
//
// Without an InterruptScope nothing is installed: a signal keeps its default
// action (the process ends at once) and checkInterrupted() never throws.
#pragma once

#include <atomic>
#include <string>
#include <string_view>
#include <thirdeye/core/Error.hpp>

namespace te {

/// Thrown by checkInterrupted(): an Error (the message is printed as is)
/// that also carries the signal, for the exit code.
class Interrupted : public Error {
public:
    /// `signal` that stopped the work (SIGINT, SIGTERM); `what` says where.
    Interrupted(int signal, const std::string& what) : Error(what), m_signal(signal) {}
    /// The signal's number.
    int signal() const { return m_signal; }
    /// 128 + the signal's number: 130 for SIGINT, 143 for SIGTERM.
    int exitCode() const { return 128 + m_signal; }

private:
    int m_signal;
};

/// Installs handlers for SIGINT and SIGTERM that set the flag, and clears
/// it (the outermost scope only: an inner one keeps a signal that came); the
/// destructor restores the previous handlers (and the outermost clears the
/// flag again). For the main thread.
class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    void (*m_previousInt)(int);
    void (*m_previousTerm)(int);
};

/// The flag itself (for App::setStopFlag and other pollers of an atomic).
const std::atomic<bool>& interruptFlag();

/// Whether SIGINT or SIGTERM arrived since the innermost scope began.
bool interruptRequested();

/// The signal that set the flag (SIGINT or SIGTERM), 0 when none did.
int interruptSignal();

/// Sets the flag as the handler does (tests; a GUI's quit button).
void requestInterrupt(int signal);

/// Throws te::Interrupted ("interrupted (SIGTERM) while <doing>") once a
/// signal came; cheap enough (one relaxed load) to call in inner loops.
void checkInterrupted(std::string_view doing);

} // namespace te
