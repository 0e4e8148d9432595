#include <algorithm>
#include <cmath>
#include <limits>
#include <thirdeye/effects/PoissonDisk.hpp>

namespace te {

namespace {

// xorshift32: tiny, portable, deterministic.
struct Rng {
    std::uint32_t state;
    float next() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return static_cast<float>(state >> 8) * (1.0f / 16777216.0f); // [0, 1)
    }
};

glm::vec2 inDisk(Rng& rng) {
    // Uniform over the disk's area: radius from the square root.
    const float r = std::sqrt(rng.next());
    const float a = rng.next() * 6.28318530718f;
    return {r * std::cos(a), r * std::sin(a)};
}

float distanceSquared(glm::vec2 a, glm::vec2 b) {
    const glm::vec2 d = a - b;
    return d.x * d.x + d.y * d.y;
}

} // namespace

std::vector<glm::vec2> poissonDisk(int count, std::uint32_t seed) {
    std::vector<glm::vec2> points;
    if (count <= 0)
        return points;
    points.reserve(static_cast<std::size_t>(count));
    Rng rng{seed ? seed : 1u};
    constexpr int kCandidates = 32; // per point: more = closer to a true Poisson disk
    for (int i = 0; i < count; ++i) {
        glm::vec2 best{0.0f};
        float bestDistance = -1.0f;
        for (int c = 0; c < kCandidates; ++c) {
            const glm::vec2 q = inDisk(rng);
            float nearest = std::numeric_limits<float>::max();
            for (const auto& p : points)
                nearest = std::min(nearest, distanceSquared(p, q));
            // The rim counts as a neighbour at 1.5x its distance, so the
            // disk is filled to its edge without crowding it.
            const float rim = 1.5f * (1.0f - std::sqrt(q.x * q.x + q.y * q.y));
            nearest = std::min(nearest, rim * rim);
            if (nearest > bestDistance) {
                bestDistance = nearest;
                best = q;
            }
        }
        points.push_back(best);
    }
    return points;
}

float minimumDistance(const std::vector<glm::vec2>& points) {
    if (points.size() < 2)
        return 0.0f;
    float m = std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = i + 1; j < points.size(); ++j)
            m = std::min(m, distanceSquared(points[i], points[j]));
    return std::sqrt(m);
}

} // namespace te
