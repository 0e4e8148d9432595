#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <thirdeye/tracking/Pose.hpp>
#include <thirdeye/tracking/PoseFilter.hpp>

namespace te {
namespace {

const cv::Vec3d kR(2.9, 0.2, -0.3), kT(0.05, -0.02, 0.6);

TEST(PoseFilterTest, FirstSamplePassesThrough) {
    OneEuroPoseFilter f;
    cv::Vec3d r = kR, t = kT;
    f.apply(0.0, r, t);
    EXPECT_LT(rotationAngleDeg(r, kR), 1e-9);
    EXPECT_LT(cv::norm(t - kT), 1e-12);
}

TEST(PoseFilterTest, ReducesJitterOfAStaticPose) {
    std::mt19937 rng(7);
    std::normal_distribution<double> tn(0, 0.002), rn(0, 0.01);
    OneEuroPoseFilter f;
    double rawT = 0, filtT = 0, rawR = 0, filtR = 0;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
        cv::Vec3d r = kR + cv::Vec3d(rn(rng), rn(rng), rn(rng));
        cv::Vec3d t = kT + cv::Vec3d(tn(rng), tn(rng), tn(rng));
        const double er = rotationAngleDeg(r, kR), et = cv::norm(t - kT);
        f.apply(i / 30.0, r, t);
        if (i < 30)
            continue; // settle
        rawR += er * er;
        rawT += et * et;
        filtR += std::pow(rotationAngleDeg(r, kR), 2);
        filtT += std::pow(cv::norm(t - kT), 2);
    }
    EXPECT_LT(filtT, 0.25 * rawT);
    EXPECT_LT(filtR, 0.25 * rawR);
}

TEST(PoseFilterTest, FollowsAMoveWithLittleLag) {
    OneEuroPoseFilter f;
    cv::Vec3d r = kR, t = kT;
    f.apply(0.0, r, t);
    // The marker then moves 2 cm per frame along x for a second.
    cv::Vec3d out;
    for (int i = 1; i <= 30; ++i) {
        r = kR;
        t = kT + cv::Vec3d(0.02 * i, 0, 0);
        f.apply(i / 30.0, r, t);
        out = t;
    }
    const double truth = kT[0] + 0.02 * 30;
    EXPECT_LT(std::abs(out[0] - truth), 0.02); // lags less than one frame's motion
}

TEST(PoseFilterTest, RepeatedTimestampsUseTheNominalRate) {
    OneEuroPoseFilter f;
    cv::Vec3d r = kR, t = kT;
    f.apply(5.0, r, t);
    r = kR;
    t = kT + cv::Vec3d(0.01, 0, 0);
    f.apply(5.0, r, t); // same timestamp: must not divide by zero
    EXPECT_TRUE(std::isfinite(t[0]));
    EXPECT_GT(t[0], kT[0]);
    EXPECT_LT(t[0], kT[0] + 0.01);
}

TEST(PoseFilterTest, ResetForgetsHistory) {
    OneEuroPoseFilter f;
    cv::Vec3d r = kR, t = kT;
    f.apply(0.0, r, t);
    f.reset();
    cv::Vec3d r2(0.1, 0.2, 0.3), t2(1, 2, 3);
    const cv::Vec3d r2in = r2, t2in = t2;
    f.apply(1.0 / 30, r2, t2);
    EXPECT_LT(cv::norm(t2 - t2in), 1e-12);
    EXPECT_LT(rotationAngleDeg(r2, r2in), 1e-9);
}

} // namespace
} // namespace te
