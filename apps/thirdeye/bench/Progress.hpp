// A one-line progress bar on stderr, redrawn in place ("\r"); drawn only
// when stderr is a terminal, so logs and CI output stay clean.
#pragma once

#include <string>

namespace te::bench {

class ProgressBar {
public:
    /// Enabled when `enabled` and stderr is a TTY.
    explicit ProgressBar(bool enabled = true);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;
    bool enabled() const { return m_enabled; }
    /// `fraction` in [0, 1]; redraws at most ~10 times a second.
    void update(double fraction, const std::string& what);
    /// Clears the line.
    void done();

private:
    bool m_enabled;
    double m_last = 0;
    std::size_t m_width = 0;
};

} // namespace te::bench
