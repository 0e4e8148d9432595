#include <algorithm>
#include <bench/Progress.hpp>
#include <cstdio>
#include <string>
#include <thirdeye/core/Stats.hpp>
#include <unistd.h>

namespace te::bench {

ProgressBar::ProgressBar(bool enabled) : m_enabled(enabled && ::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    done();
}

void ProgressBar::update(double fraction, const std::string& what) {
    if (!m_enabled)
        return;
    const double now = nowSeconds();
    if (now - m_last < 0.1 && fraction < 1.0)
        return;
    m_last = now;
    fraction = std::clamp(fraction, 0.0, 1.0);
    constexpr int kBar = 30;
    const int filled = static_cast<int>(fraction * kBar + 0.5);
    std::string line = "\r[" + std::string(static_cast<std::size_t>(filled), '#') +
                       std::string(static_cast<std::size_t>(kBar - filled), ' ') + "] ";
    char pct[16];
    std::snprintf(pct, sizeof pct, "%3d%% ", static_cast<int>(fraction * 100 + 0.5));
    line += pct + what;
    const std::size_t shown = line.size();
    if (shown < m_width)
        line += std::string(m_width - shown, ' '); // erase a longer previous line
    m_width = shown;
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
}

void ProgressBar::done() {
    if (!m_enabled || m_width == 0)
        return;
    std::fprintf(stderr, "\r%s\r", std::string(m_width, ' ').c_str());
    std::fflush(stderr);
    m_width = 0;
}

} // namespace te::bench
