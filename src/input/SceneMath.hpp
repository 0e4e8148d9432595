// Small math shared by the parts of the synthetic scene (private): a random
// generator fixed by its seed, rigid-pose helpers, and the projective maps
// the table and marker resamplers evaluate per pixel.
//
//   detail::Rng rng = detail::frameRng(seed, frameIndex, stream);
//   const double angle = rng.uniform(10, 60);
#pragma once

#include <cstdint>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace te::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline double rad(double deg) {
    return deg * kPi / 180.0;
}

/// SplitMix64: a tiny generator whose output is fixed by its seed on every
/// platform (std:: distributions are not), so sweeps are reproducible.
struct Rng {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
};

/// The generator of frame `index` for one use (`stream`): frames depend
/// only on (seed, index), so they can be rendered in any order.
inline Rng frameRng(std::uint64_t seed, std::int64_t index, std::uint64_t stream) {
    Rng r{seed * 0x2545F4914F6CDD1Dull + stream};
    r.s ^= static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull;
    r.next();
    return r;
}

inline cv::Matx44d makePose(const cv::Matx33d& R, const cv::Vec3d& t) {
    return {R(0, 0), R(0, 1), R(0, 2), t[0], R(1, 0), R(1, 1), R(1, 2), t[1],
            R(2, 0), R(2, 1), R(2, 2), t[2], 0,       0,       0,       1};
}
inline cv::Matx33d rotationOf(const cv::Matx44d& T) {
    return {T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), T(2, 0), T(2, 1), T(2, 2)};
}
inline cv::Vec3d translationOf(const cv::Matx44d& T) {
    return {T(0, 3), T(1, 3), T(2, 3)};
}
inline cv::Matx44d invertPose(const cv::Matx44d& T) {
    const cv::Matx33d Rt = rotationOf(T).t();
    return makePose(Rt, -(Rt * translationOf(T)));
}

/// Rotation by `angle` about the unit `axis`.
inline cv::Matx33d axisAngle(const cv::Vec3d& axis, double angle) {
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(axis * angle), R);
    return R;
}

/// From normalised camera coordinates of a ray to (X, Y, w) on the z = 0
/// plane of `planeToCamera`: the plane point is (X/w, Y/w), in front of the
/// camera when w > 0.
inline cv::Matx33d rayToPlane(const cv::Matx44d& planeToCamera) {
    const cv::Matx33d M(planeToCamera(0, 0), planeToCamera(0, 1), planeToCamera(0, 3),
                        planeToCamera(1, 0), planeToCamera(1, 1), planeToCamera(1, 3),
                        planeToCamera(2, 0), planeToCamera(2, 1), planeToCamera(2, 3));
    return M.inv();
}

/// Views a growing byte buffer as a Mat (the per-frame scratch images change
/// size with the marker regions; this allocates only when they grow).
inline cv::Mat scratch(std::vector<unsigned char>& buf, int rows, int cols, int type) {
    const std::size_t need = std::size_t(rows) * cols * CV_ELEM_SIZE(type);
    if (buf.size() < need)
        buf.resize(need);
    return cv::Mat(rows, cols, type, buf.data());
}

/// A 3x3 projective map in floats, passed by value so the loops using it
/// hold it in registers (nothing they write can alias it).
struct Projective {
    float t0, t1, t2, t3, t4, t5, t6, t7, t8;
    explicit Projective(const cv::Matx33d& T)
        : t0(float(T(0, 0))), t1(float(T(0, 1))), t2(float(T(0, 2))), t3(float(T(1, 0))),
          t4(float(T(1, 1))), t5(float(T(1, 2))), t6(float(T(2, 0))), t7(float(T(2, 1))),
          t8(float(T(2, 2))) {}
};

/// One map entry: the texel (x, y) that ray/pixel (a, b) sees, or (-lim,
/// -lim) (outside every texture) when the plane is behind the camera.
inline void mapEntry(const Projective& h, float a, float b, float lim, float* __restrict out) {
    const float w = h.t6 * a + h.t7 * b + h.t8;
    const bool hit = w > 1e-12f;
    const float iw = 1.0f / (hit ? w : 1.0f);
    float x = (h.t0 * a + h.t1 * b + h.t2) * iw, y = (h.t3 * a + h.t4 * b + h.t5) * iw;
    x = x < lim ? x : lim;
    x = x > -lim ? x : -lim;
    y = y < lim ? y : lim;
    y = y > -lim ? y : -lim;
    out[0] = hit ? x : -lim;
    out[1] = hit ? y : -lim;
}

/// True when the plane lies in front of the camera over the whole rectangle
/// (x0, y0, x1, y1) of the homography's input: its w is affine there, so the
/// corners decide.
inline bool inFront(const cv::Matx33d& T, const cv::Vec4d& rect) {
    for (int c = 0; c < 4; ++c) {
        const double x = c & 1 ? rect[2] : rect[0], y = c & 2 ? rect[3] : rect[1];
        if (!(T(2, 0) * x + T(2, 1) * y + T(2, 2) > 1e-12))
            return false;
    }
    return true;
}

} // namespace te::detail
