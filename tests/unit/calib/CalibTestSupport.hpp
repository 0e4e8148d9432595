// Helpers for the calib tests: synthetic chessboard views seen by a known
// camera, and a scratch folder removed at the end of each test.
#pragma once

#include <filesystem>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

namespace te::test {

/// A fresh empty folder under the build tree, removed by the destructor.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path = std::filesystem::path(THIRDEYE_BINARY_DIR) / "test-scratch" / "calib" /
                 (std::string(info->test_suite_name()) + "." + info->name());
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

/// Number of files (recursively) in `dir`.
inline int fileCount(const std::filesystem::path& dir) {
    int n = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            ++n;
    return n;
}

/// A chessboard of `inner` inner corners, square `square` metres, one white
/// square of paper around it, seen by the distortion-free camera `K` from
/// pose (rvec, tvec) — board point (x*square, y*square, 0) is inner corner
/// (x, y). Rendered 4x supersampled, then area-averaged: sharp but not aliased.
inline cv::Mat renderChessboardView(cv::Size inner, double square, const cv::Matx33d& K,
                                    const cv::Vec3d& rvec, const cv::Vec3d& tvec, cv::Size image) {
    const int pp = 100; // texture pixels per square
    const cv::Size squares(inner.width + 1, inner.height + 1);
    cv::Mat tex((squares.height + 2) * pp, (squares.width + 2) * pp, CV_8UC1, cv::Scalar(235));
    for (int y = 0; y < squares.height; ++y)
        for (int x = 0; x < squares.width; ++x)
            if ((x + y) % 2 == 0)
                tex(cv::Rect((x + 1) * pp, (y + 1) * pp, pp, pp)).setTo(cv::Scalar(20));
    // Board metres -> texture pixels (pixel centres at integers).
    const double u0 = 2 * pp - 0.5;
    const cv::Matx33d A(pp / square, 0, u0, 0, pp / square, u0, 0, 0, 1);
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    const cv::Matx33d Rt(R(0, 0), R(0, 1), tvec[0], R(1, 0), R(1, 1), tvec[1], R(2, 0), R(2, 1),
                         tvec[2]);
    const cv::Matx33d S(4, 0, 1.5, 0, 4, 1.5, 0, 0, 1); // 1x pixel -> 4x pixel
    const cv::Matx33d H = S * K * Rt * A.inv();
    cv::Mat big;
    cv::warpPerspective(tex, big, cv::Mat(H), image * 4, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                        cv::Scalar(128));
    cv::Mat out;
    cv::resize(big, out, image, 0, 0, cv::INTER_AREA);
    return out;
}

/// Pose `i` of a fixed varied set: the board centre near the image centre,
/// tilted by up to ~0.45 rad about x and y, 0.45..0.7 m away.
inline void syntheticPose(int i, cv::Size inner, double square, cv::Vec3d& rvec, cv::Vec3d& tvec) {
    static const double tilts[][3] = {{0.0, 0.0, 0.0},   {0.4, 0.0, 0.1},   {-0.4, 0.1, -0.1},
                                      {0.0, 0.45, 0.2},  {0.1, -0.45, 0.0}, {0.3, 0.3, -0.2},
                                      {-0.3, -0.3, 0.3}, {0.25, -0.2, 0.5}, {-0.2, 0.35, -0.4},
                                      {0.35, 0.1, 0.05}};
    static const double shifts[][3] = {
        {0.0, 0.0, 0.55},    {0.02, -0.01, 0.6}, {-0.03, 0.02, 0.5},  {0.03, 0.03, 0.65},
        {-0.02, -0.03, 0.6}, {0.05, 0.0, 0.7},   {-0.05, 0.02, 0.65}, {0.0, 0.04, 0.6},
        {0.04, -0.02, 0.55}, {-0.04, -0.04, 0.7}};
    const auto& t = tilts[i % 10];
    const auto& s = shifts[i % 10];
    rvec = cv::Vec3d(t[0], t[1], t[2]);
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    const cv::Vec3d centre((inner.width - 1) * square / 2, (inner.height - 1) * square / 2, 0);
    tvec = cv::Vec3d(s[0], s[1], s[2]) - R * centre;
}

} // namespace te::test
