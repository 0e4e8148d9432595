#include <cmath>
#include <gtest/gtest.h>
#include <thirdeye/effects/PoissonDisk.hpp>

using namespace te;

TEST(PoissonDisk, PointsLieInTheUnitDiskAndAreWellSpread) {
    for (int n : {4, 8, 16, 32, 64}) {
        const auto p = poissonDisk(n);
        ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
        for (const auto& q : p)
            EXPECT_LE(std::hypot(q.x, q.y), 1.0f + 1e-6f);
        // Hexagonal packing of n disks in the unit disk allows a spacing of
        // about 1.9 / sqrt(n); a good blue-noise set keeps more than a third
        // of it, white noise typically a small fraction.
        EXPECT_GT(minimumDistance(p), 0.6f / std::sqrt(static_cast<float>(n))) << n;
    }
}

TEST(PoissonDisk, CoversTheDiskNotJustItsCentre) {
    const auto p = poissonDisk(32);
    float far = 0;
    glm::vec2 mean(0);
    for (const auto& q : p) {
        far = std::max(far, std::hypot(q.x, q.y));
        mean += q / 32.0f;
    }
    EXPECT_GT(far, 0.75f);
    EXPECT_LT(std::hypot(mean.x, mean.y), 0.15f);
}

TEST(PoissonDisk, SameSeedSamePoints) {
    EXPECT_EQ(poissonDisk(16, 7), poissonDisk(16, 7));
    EXPECT_NE(poissonDisk(16, 7), poissonDisk(16, 8));
    EXPECT_TRUE(poissonDisk(0).empty());
}
