#include <algorithm>
#include <cassert>
#include <cstdio>
#include <numeric>
#include <thirdeye/core/Stats.hpp>

namespace te {

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

Stats::Stats(std::size_t capacity) : m_capacity(capacity == 0 ? 1 : capacity) {}

Stats::StageId Stats::stage(std::string_view name) {
    for (std::size_t i = 0; i < m_stages.size(); ++i)
        if (m_stages[i].name == name)
            return i;
    Stage s;
    s.name = std::string(name);
    s.ring.reserve(m_capacity);
    m_stages.push_back(std::move(s));
    return m_stages.size() - 1;
}

void Stats::add(StageId id, double ms) {
    assert(id < m_stages.size());
    Stage& s = m_stages[id];
    if (s.ring.size() < m_capacity) {
        s.ring.push_back(ms); // within reserved capacity: no allocation
    } else {
        s.ring[s.next] = ms;
    }
    s.next = (s.next + 1) % m_capacity;
    ++s.total;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    const double frac = pos - static_cast<double>(lo);
    return v[lo] + (v[hi] - v[lo]) * frac;
}

std::vector<Stats::Summary> Stats::summary() const {
    std::vector<Summary> out;
    out.reserve(m_stages.size());
    for (const Stage& s : m_stages) {
        Summary sum;
        sum.name = s.name;
        sum.count = s.total;
        if (!s.ring.empty()) {
            sum.median = percentile(s.ring, 50);
            sum.p95 = percentile(s.ring, 95);
            sum.mean = std::accumulate(s.ring.begin(), s.ring.end(), 0.0) /
                       static_cast<double>(s.ring.size());
            auto [mn, mx] = std::minmax_element(s.ring.begin(), s.ring.end());
            sum.min = *mn;
            sum.max = *mx;
        }
        out.push_back(std::move(sum));
    }
    return out;
}

std::string Stats::report() const {
    // The name column fits the longest stage name (at least 16 wide), so
    // "tracking (ms per frame)" keeps the figures under their headings.
    const std::vector<Summary> rows = summary();
    int width = 16;
    for (const Summary& s : rows)
        width = std::max(width, static_cast<int>(s.name.size()));
    std::string out;
    char line[400];
    std::snprintf(line, sizeof line, "%-*s %8s %10s %10s %10s\n", width, "stage", "frames",
                  "median ms", "p95 ms", "mean ms");
    out += line;
    for (const Summary& s : rows) {
        std::snprintf(line, sizeof line, "%-*.*s %8zu %10.3f %10.3f %10.3f\n", width, 300,
                      s.name.c_str(), s.count, s.median, s.p95, s.mean);
        out += line;
    }
    return out;
}

void Stats::clear() {
    for (Stage& s : m_stages) {
        s.ring.clear();
        s.next = 0;
        s.total = 0;
    }
}

} // namespace te
