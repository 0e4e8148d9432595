#include "Calibration.hpp"
#include "Distortion.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) {
    return deg * kPi / 180.0;
}

constexpr int kPaper = 235; // white of the printed sheet
constexpr int kInk = 22;    // black of the printed marker
constexpr int kTexelsPerMetre = 2500;
const cv::Scalar kBackground(52, 48, 46); // the room beyond the table (BGR)
// Noise comes from one tile of Gaussian samples made at start, read at a
// per-frame random offset with wrap-around (a fresh field per frame would
// cost more than the rest of the frame).
constexpr int kNoiseTileWidth = 1024, kNoiseTileHeight = 512;
constexpr int kMaxCellTexels = 512;
// Marker texels per sample in the most compressed direction: below 1 the
// bitmap is never undersampled (measured edge error: 0.05 px worst at 0.7,
// 0.07 at 1.0, 0.1 at 2).
constexpr double kTexelsPerSample = 0.7;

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

Rng frameRng(std::uint64_t seed, std::int64_t index, std::uint64_t stream) {
    Rng r{seed * 0x2545F4914F6CDD1Dull + stream};
    r.s ^= static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull;
    r.next();
    return r;
}

cv::Matx44d makePose(const cv::Matx33d& R, const cv::Vec3d& t) {
    return {R(0, 0), R(0, 1), R(0, 2), t[0], R(1, 0), R(1, 1), R(1, 2), t[1],
            R(2, 0), R(2, 1), R(2, 2), t[2], 0,       0,       0,       1};
}
cv::Matx33d rotationOf(const cv::Matx44d& T) {
    return {T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), T(2, 0), T(2, 1), T(2, 2)};
}
cv::Vec3d translationOf(const cv::Matx44d& T) {
    return {T(0, 3), T(1, 3), T(2, 3)};
}
cv::Matx44d invertPose(const cv::Matx44d& T) {
    const cv::Matx33d Rt = rotationOf(T).t();
    return makePose(Rt, -(Rt * translationOf(T)));
}

/// Rotation by `angle` about the unit `axis`.
cv::Matx33d axisAngle(const cv::Vec3d& axis, double angle) {
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(axis * angle), R);
    return R;
}

/// From normalised camera coordinates of a ray to (X, Y, w) on the z = 0
/// plane of `planeToCamera`: the plane point is (X/w, Y/w), in front of the
/// camera when w > 0.
cv::Matx33d rayToPlane(const cv::Matx44d& planeToCamera) {
    const cv::Matx33d M(planeToCamera(0, 0), planeToCamera(0, 1), planeToCamera(0, 3),
                        planeToCamera(1, 0), planeToCamera(1, 1), planeToCamera(1, 3),
                        planeToCamera(2, 0), planeToCamera(2, 1), planeToCamera(2, 3));
    return M.inv();
}

/// Views a growing byte buffer as a Mat (the per-frame scratch images change
/// size with the marker regions; this allocates only when they grow).
cv::Mat scratch(std::vector<unsigned char>& buf, int rows, int cols, int type) {
    const std::size_t need = std::size_t(rows) * cols * CV_ELEM_SIZE(type);
    if (buf.size() < need)
        buf.resize(need);
    return cv::Mat(rows, cols, type, buf.data());
}

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

/// sin(2 pi t), from a table (the wood texture needs millions of them).
double sinTurns(double t) {
    static constexpr int kN = 4096;
    static const std::vector<double> table = [] {
        std::vector<double> v(kN + 1);
        for (int i = 0; i <= kN; ++i)
            v[i] = std::sin(2 * kPi * i / kN);
        return v;
    }();
    const double f = (t - std::floor(t)) * kN;
    const int i = std::min(int(f), kN - 1);
    return table[i] + (table[i + 1] - table[i]) * (f - i);
}

/// A 3x3 projective map in floats, passed by value so the loops below hold
/// it in registers (nothing they write can alias it).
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

/// Map for n interleaved rays (xn, yn).
void mapRays(const float* __restrict rays, float* __restrict map, int n, Projective h, float lim) {
    for (int x = 0; x < n; ++x)
        mapEntry(h, rays[2 * x], rays[2 * x + 1], lim, map + 2 * x);
}

/// Map for n pixel positions (u0 + x du, v) (no distortion: h includes K^-1).
void mapPixels(float u0, float du, float v, float* __restrict map, int n, Projective h, float lim) {
    for (int x = 0; x < n; ++x)
        mapEntry(h, u0 + float(x) * du, v, lim, map + 2 * x);
}

void applyGain(std::uint8_t* __restrict p, const std::uint16_t* __restrict g, int n) {
    for (int x = 0; x < n; ++x) {
        const unsigned v = (unsigned(p[x]) * g[x] + 2048u) >> 12;
        p[x] = static_cast<std::uint8_t>(v < 255u ? v : 255u);
    }
}

void addNoise(std::uint8_t* __restrict p, const std::int16_t* __restrict noise, int n) {
    for (int x = 0; x < n; ++x) {
        int v = int(p[x]) + noise[x];
        v = v < 0 ? 0 : v;
        p[x] = static_cast<std::uint8_t>(v > 255 ? 255 : v);
    }
}

/// True when the plane lies in front of the camera over the whole rectangle
/// (x0, y0, x1, y1) of the homography's input: its w is affine there, so the
/// corners decide.
bool inFront(const cv::Matx33d& T, const cv::Vec4d& rect) {
    for (int c = 0; c < 4; ++c) {
        const double x = c & 1 ? rect[2] : rect[0], y = c & 2 ? rect[3] : rect[1];
        if (!(T(2, 0) * x + T(2, 1) * y + T(2, 2) > 1e-12))
            return false;
    }
    return true;
}

struct MarkerArt {
    int id = 0;
    std::vector<cv::Mat> levels; // [k]: 2^k texels per cell, built on first use
};

} // namespace

cv::Matx44d lookAtPose(const cv::Vec3d& target, double distance, double elevation, double azimuth,
                       double roll) {
    const double e = rad(elevation), a = rad(azimuth);
    const cv::Vec3d dir(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const cv::Vec3d C = target + distance * dir;
    const cv::Vec3d z = -dir;
    const cv::Vec3d x(-std::sin(a), std::cos(a), 0); // tangent: image x follows increasing azimuth
    const cv::Vec3d y = z.cross(x);
    cv::Matx33d R(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    if (roll != 0)
        R = axisAngle({0, 0, 1}, rad(roll)) * R;
    return makePose(R, -(R * C));
}

struct SyntheticScene::Impl {
    SyntheticOptions o;
    CameraIntrinsics cam;
    detail::Distortion dist;
    cv::Matx33d Kinv;
    cv::Ptr<cv::aruco::Dictionary> dict;
    int cells = 0; // cells across a marker, border included
    std::vector<cv::Matx44d> markerToWorld;
    std::vector<MarkerArt> art;

    cv::Mat table; // BGR texture, kTexelsPerMetre
    cv::Mat rays; // CV_32FC2 (W+2)x(H+2): undistorted normalised ray of pixel (x-1, y-1); NaN: none
    cv::Mat gain; // CV_16UC1 gain, 12 fractional bits; empty when off
    cv::Mat noise; // CV_16SC3 noise tile (W+pad)x(H+pad); empty when off
    cv::Mat motionKernel, defocusKernel;

    // Per-frame buffers.
    cv::Mat tableMap, bgr, tmp;
    std::vector<unsigned char> mapBuf, superBuf, areaBuf, jpeg;
    Timings timings;

    explicit Impl(SyntheticOptions opts) : o(std::move(opts)) {
        validate();
        setupCamera();
        setupMarkers();
        buildTable();
        buildRays();
        buildDegradations();
    }

    int width() const { return o.size.width; }
    int height() const { return o.size.height; }

    void validate() const {
        const std::string k = "input.synthetic.";
        if (o.size.width < 16 || o.size.height < 16)
            throw Error("input.size: the synthetic scene needs at least 16x16 pixels, got " +
                        std::to_string(o.size.width) + "x" + std::to_string(o.size.height));
        storageSize(o.pixelFormat, o.size); // throws for odd sizes in 4:2:0
        if (o.ids.empty())
            throw Error(k + "ids: the scene needs at least one marker id");
        if (!(o.markerSize > 0))
            throw Error(k + "markersize must be positive, got " + num(o.markerSize));
        if (!(o.quietZone >= 0))
            throw Error(k + "quietzone must be >= 0, got " + num(o.quietZone));
        if (!(o.fps > 0))
            throw Error(k + "fps must be positive, got " + num(o.fps));
        if (o.supersample < 1 || o.supersample > 4)
            throw Error(k + "supersample must be 1..4, got " + std::to_string(o.supersample));
        if (!(o.fov > 1 && o.fov < 170))
            throw Error(k + "camera.fov must be in (1, 170) degrees, got " + num(o.fov));
        if (!o.distortion.empty() && o.distortion.size() != 4 && o.distortion.size() != 5 &&
            o.distortion.size() != 8)
            throw Error(k +
                        "camera.distortion needs 4, 5 or 8 coefficients (k1 k2 p1 p2 [k3 [k4 k5 "
                        "k6]]), got " +
                        std::to_string(o.distortion.size()));
        const auto& t = o.trajectory;
        if (!(t.distance > 0))
            throw Error(k + "trajectory.distance must be positive, got " + num(t.distance));
        if (t.period < 2)
            throw Error(k + "trajectory.period must be at least 2 frames, got " +
                        std::to_string(t.period));
        if (!(t.angleMin >= 0 && t.angleMin <= t.angleMax && t.angleMax < 89))
            throw Error(
                k + "trajectory.anglemin/anglemax must satisfy 0 <= min <= max < 89 degrees, got " +
                num(t.angleMin) + ", " + num(t.angleMax));
        if (!(t.widthMin > 0 && t.widthMin <= t.widthMax))
            throw Error(k + "trajectory.widthmin/widthmax must satisfy 0 < min <= max, got " +
                        num(t.widthMin) + ", " + num(t.widthMax));
        const auto& d = o.degrade;
        if (d.noise < 0 || d.motionBlur < 0 || d.defocus < 0 || d.gradient < 0 || d.gradient >= 1)
            throw Error(
                k + "degrade: noise, motionblur and defocus must be >= 0 and gradient in [0, 1)");
        if (d.jpegQuality < 0 || d.jpegQuality > 100)
            throw Error(k + "degrade.jpegquality must be 0 (off) .. 100, got " +
                        std::to_string(d.jpegQuality));
    }

    void setupCamera() {
        if (o.intrinsics) {
            cam = detail::scaleIntrinsics(*o.intrinsics, o.size);
        } else if (!o.calibrationFile.empty()) {
            CameraIntrinsics c =
                detail::loadIntrinsics(o.calibrationFile, "input.synthetic.camera.calibrationfile");
            if (c.imageSize.width <= 0)
                logWarning("input.synthetic.camera.calibrationfile: '" + o.calibrationFile +
                           "' has no image_width/image_height; using its intrinsics unscaled for " +
                           std::to_string(width()) + "x" + std::to_string(height()));
            cam = detail::scaleIntrinsics(c, o.size);
        } else {
            const double f = 0.5 * width() / std::tan(rad(o.fov) / 2);
            cam.K = cv::Matx33d(f, 0, (width() - 1) / 2.0, 0, f, (height() - 1) / 2.0, 0, 0, 1);
            cam.imageSize = o.size;
        }
        if (!o.distortion.empty())
            cam.distortion = cv::Mat(o.distortion, true).reshape(1, 1);
        if (cam.distortion.empty())
            cam.distortion = cv::Mat::zeros(1, 5, CV_64F);
        if (cam.distortion.cols > 8)
            throw Error("input.synthetic.camera: distortion models with more than 8 coefficients "
                        "(thin prism, tilt) are not supported by the synthetic scene");
        dist = detail::Distortion::from(cam.distortion);
        Kinv = cam.K.inv();
    }

    void setupMarkers() {
        dict = arucoDictionary(o.dictionary);
        cells = dict->markerSize + 2;
        const int n = static_cast<int>(o.ids.size());
        for (int i = 0; i < n; ++i) {
            if (o.ids[i] < 0 || o.ids[i] >= dict->bytesList.rows)
                throw Error("input.synthetic.ids: id " + std::to_string(o.ids[i]) + " is not in " +
                            o.dictionary + " (ids 0.." + std::to_string(dict->bytesList.rows - 1) +
                            ")");
            art.push_back({o.ids[i], {}});
        }
        const double paper = o.markerSize * (1 + 2 * o.quietZone);
        if (o.layout == SyntheticOptions::Layout::Positions) {
            if (o.positions.size() != 3 * o.ids.size())
                throw Error("input.synthetic.positions: needs x, y, rotation for each of the " +
                            std::to_string(n) + " markers (" + std::to_string(3 * n) +
                            " numbers), got " + std::to_string(o.positions.size()));
            for (int i = 0; i < n; ++i) {
                const cv::Matx33d R = axisAngle({0, 0, 1}, rad(o.positions[3 * i + 2]));
                markerToWorld.push_back(
                    makePose(R, {o.positions[3 * i], o.positions[3 * i + 1], 0}));
            }
        } else {
            const int cols =
                o.columns > 0 ? o.columns : static_cast<int>(std::ceil(std::sqrt(double(n))));
            const int rows = (n + cols - 1) / cols;
            const double step = o.spacing > 0 ? o.spacing : 1.5 * paper;
            for (int i = 0; i < n; ++i) {
                const double x = (i % cols - (cols - 1) / 2.0) * step;
                const double y = ((rows - 1) / 2.0 - i / cols) * step;
                markerToWorld.push_back(makePose(cv::Matx33d::eye(), {x, y, 0}));
            }
        }
        if (!(o.tableWidth > 0 && o.tableHeight > 0))
            throw Error("input.synthetic.table: width and height must be positive");
        for (int i = 0; i < n; ++i) {
            for (int c = 0; c < 4; ++c) {
                const cv::Vec4d p((c == 1 || c == 2 ? 0.5 : -0.5) * paper,
                                  (c < 2 ? 0.5 : -0.5) * paper, 0, 1);
                const cv::Vec4d w = markerToWorld[i] * p;
                if (std::abs(w[0]) > o.tableWidth / 2 + 1e-9 ||
                    std::abs(w[1]) > o.tableHeight / 2 + 1e-9)
                    throw Error("input.synthetic: marker " + std::to_string(o.ids[i]) + " at (" +
                                num(markerToWorld[i](0, 3)) + ", " + num(markerToWorld[i](1, 3)) +
                                ") m does not fit on the " + num(o.tableWidth) + " x " +
                                num(o.tableHeight) +
                                " m table; enlarge input.synthetic.table.width/height or move it");
            }
        }
    }

    void buildTable() {
        const int tw = std::max(2, int(std::lround(o.tableWidth * kTexelsPerMetre)));
        const int th = std::max(2, int(std::lround(o.tableHeight * kTexelsPerMetre)));
        cv::RNG rng(o.seed * 7919 + 17);
        if (o.texture == SyntheticOptions::Texture::Plain) {
            cv::Mat n(std::max(2, th / 64), std::max(2, tw / 64), CV_32F);
            rng.fill(n, cv::RNG::UNIFORM, 0.9, 1.0);
            cv::resize(n, n, {tw, th}, 0, 0, cv::INTER_CUBIC);
            table.create(th, tw, CV_8UC3);
            for (int y = 0; y < th; ++y)
                for (int x = 0; x < tw; ++x) {
                    const float v = n.at<float>(y, x);
                    table.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(150 * v),
                                                          cv::saturate_cast<uchar>(155 * v),
                                                          cv::saturate_cast<uchar>(160 * v));
                }
            return;
        }
        // Wood: planks along x; rings warped by smooth noise; fibres as
        // streaks stretched along the grain; dark seams between planks.
        cv::Mat warp(std::max(2, th / 40), std::max(2, tw / 500), CV_32F); // grain runs along x
        rng.fill(warp, cv::RNG::UNIFORM, -1.0, 1.0);
        cv::resize(warp, warp, {tw, th}, 0, 0, cv::INTER_CUBIC);
        cv::Mat fibre(std::max(2, th / 3), std::max(2, tw / 80), CV_32F);
        rng.fill(fibre, cv::RNG::UNIFORM, -1.0, 1.0);
        cv::resize(fibre, fibre, {tw, th}, 0, 0, cv::INTER_LINEAR);
        const double plank = 0.12 * kTexelsPerMetre;
        const int planks = int(std::ceil(th / plank)) + 1;
        std::vector<double> tint(planks), phase(planks);
        for (int p = 0; p < planks; ++p) {
            tint[p] = rng.uniform(0.85, 1.1);
            phase[p] = rng.uniform(0.0, 10.0);
        }
        const cv::Vec3d base(52, 98, 150); // BGR of a mid-brown wood
        table.create(th, tw, CV_8UC3);
        cv::parallel_for_(cv::Range(0, th), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y) {
                const int p = int(y / plank);
                const double inPlank = y - p * plank;
                const double shade = tint[p] * (inPlank < 2.0 ? 0.45 : 1.0); // dark seams
                const float* wr = warp.ptr<float>(y);
                const float* fr = fibre.ptr<float>(y);
                uchar* out = table.ptr<uchar>(y);
                for (int x = 0; x < tw; ++x) {
                    const double ring =
                        0.5 + 0.5 * sinTurns(inPlank / 55.0 + 1.6 * wr[x] + phase[p]);
                    const double v = shade * (0.78 + 0.16 * ring * ring + 0.06 * fr[x]);
                    for (int c = 0; c < 3; ++c)
                        out[3 * x + c] = cv::saturate_cast<uchar>(base[c] * v);
                }
            }
        });
    }

    void buildRays() {
        const int W = width(), H = height();
        rays.create(H + 2, W + 2, CV_32FC2);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        cv::parallel_for_(cv::Range(0, H + 2), [&](const cv::Range& r) {
            for (int gy = r.start; gy < r.end; ++gy) {
                cv::Vec2f* row = rays.ptr<cv::Vec2f>(gy);
                double x = 0, y = 0;
                bool warm = false;
                for (int gx = 0; gx < W + 2; ++gx) {
                    const cv::Vec3d d = Kinv * cv::Vec3d(gx - 1, gy - 1, 1);
                    if (!warm) {
                        x = d[0];
                        y = d[1];
                    }
                    warm = dist.invert(d[0], d[1], x, y);
                    row[gx] = warm ? cv::Vec2f(float(x), float(y)) : cv::Vec2f(nan, nan);
                }
            }
        });
    }

    void buildDegradations() {
        const auto& d = o.degrade;
        const int W = width(), H = height();
        if (d.exposure != 0 || d.gradient > 0) {
            gain.create(H, W, CV_16UC3); // per channel, so applying it is one flat loop
            const double g0 = std::pow(2.0, d.exposure);
            const double ca = std::cos(rad(d.gradientAngle)), sa = std::sin(rad(d.gradientAngle));
            const double half = 0.5 * std::hypot(W, H);
            cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
                for (int y = r.start; y < r.end; ++y) {
                    std::uint16_t* row = gain.ptr<std::uint16_t>(y);
                    for (int x = 0; x < W; ++x) {
                        const double ramp = ((x - W / 2.0) * ca + (y - H / 2.0) * sa) / half;
                        const double g = std::clamp(g0 * (1 + d.gradient * ramp), 0.0, 15.0);
                        const auto q = static_cast<std::uint16_t>(g * 4096 + 0.5);
                        row[3 * x] = row[3 * x + 1] = row[3 * x + 2] = q;
                    }
                }
            });
        }
        if (d.noise > 0) {
            noise.create(kNoiseTileHeight, kNoiseTileWidth, CV_16SC3);
            cv::RNG rng(o.seed * 104729 + 3);
            rng.fill(noise, cv::RNG::NORMAL, 0, d.noise);
        }
        if (d.defocus > 0) {
            const int r = int(std::ceil(d.defocus));
            defocusKernel.create(2 * r + 1, 2 * r + 1, CV_32F);
            constexpr int ss = 8; // coverage of each kernel cell by the disk
            for (int ky = -r; ky <= r; ++ky)
                for (int kx = -r; kx <= r; ++kx) {
                    int inside = 0;
                    for (int i = 0; i < ss; ++i)
                        for (int j = 0; j < ss; ++j) {
                            const double px = kx - 0.5 + (j + 0.5) / ss,
                                         py = ky - 0.5 + (i + 0.5) / ss;
                            inside += px * px + py * py <= d.defocus * d.defocus;
                        }
                    defocusKernel.at<float>(ky + r, kx + r) = float(inside);
                }
            defocusKernel /= cv::sum(defocusKernel)[0];
        }
        if (d.motionBlur > 0) {
            const int r = int(std::ceil(d.motionBlur / 2)) + 1;
            motionKernel = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_32F);
            const double ca = std::cos(rad(d.motionBlurAngle)),
                         sa = std::sin(rad(d.motionBlurAngle));
            const int steps = std::max(2, int(std::ceil(d.motionBlur * 8)));
            // Symmetric samples along the segment, splatted bilinearly: the
            // kernel's centre of mass is exactly the centre (no image shift).
            for (int i = 0; i < steps; ++i) {
                const double t = (i + 0.5) / steps - 0.5;
                const double px = r + t * d.motionBlur * ca, py = r + t * d.motionBlur * sa;
                const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
                const double fx = px - x0, fy = py - y0;
                motionKernel.at<float>(y0, x0) += float((1 - fx) * (1 - fy));
                motionKernel.at<float>(y0, x0 + 1) += float(fx * (1 - fy));
                motionKernel.at<float>(y0 + 1, x0) += float((1 - fx) * fy);
                motionKernel.at<float>(y0 + 1, x0 + 1) += float(fx * fy);
            }
            motionKernel /= cv::sum(motionKernel)[0];
        }
    }

    const cv::Mat& markerLevel(int i, int k) {
        auto& levels = art[i].levels;
        if (int(levels.size()) <= k)
            levels.resize(k + 1);
        if (levels[k].empty()) {
            const int c = 1 << k;
            const int side = cells * c;
            const int qt = int(std::lround(o.quietZone * side));
            cv::Mat bits;
            cv::aruco::drawMarker(dict, art[i].id, side, bits, 1);
            cv::Mat tex(side + 2 * qt, side + 2 * qt, CV_8UC2, cv::Scalar(kPaper, 255));
            for (int y = 0; y < side; ++y) {
                const uchar* b = bits.ptr<uchar>(y);
                cv::Vec2b* t = tex.ptr<cv::Vec2b>(y + qt) + qt;
                for (int x = 0; x < side; ++x)
                    t[x] = cv::Vec2b(b[x] ? kPaper : kInk, 255);
            }
            levels[k] = tex;
        }
        return levels[k];
    }

    /// Normalised ray through image point (u, v): exact without distortion,
    /// bilinear between the per-pixel rays with it. NaN when there is none.
    cv::Vec2f rayAt(double u, double v) const {
        if (dist.none) {
            const cv::Vec3d d = Kinv * cv::Vec3d(u, v, 1);
            return {float(d[0]), float(d[1])};
        }
        const double gx = std::clamp(u + 1, 0.0, double(width()) + 1 - 1e-9);
        const double gy = std::clamp(v + 1, 0.0, double(height()) + 1 - 1e-9);
        const int x0 = std::min(int(gx), width()), y0 = std::min(int(gy), height());
        const float fx = float(gx - x0), fy = float(gy - y0);
        const cv::Vec2f* r0 = rays.ptr<cv::Vec2f>(y0) + x0;
        const cv::Vec2f* r1 = rays.ptr<cv::Vec2f>(y0 + 1) + x0;
        return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
    }

    /// Projects a point in camera coordinates; false when behind the camera.
    bool project(const cv::Vec3d& p, cv::Point2d& out) const {
        if (p[2] <= 1e-9)
            return false;
        double xd, yd;
        dist.apply(p[0] / p[2], p[1] / p[2], xd, yd);
        const cv::Vec3d q = cam.K * cv::Vec3d(xd, yd, 1);
        out = {q[0], q[1]};
        return true;
    }

    void renderTable(const cv::Matx44d& worldToCamera) {
        const int W = width(), H = height();
        const double tpm = kTexelsPerMetre;
        // World metres -> texel coordinates (texel centres at integers).
        const cv::Matx33d A(tpm, 0, o.tableWidth / 2 * tpm - 0.5, 0, -tpm,
                            o.tableHeight / 2 * tpm - 0.5, 0, 0, 1);
        const cv::Matx33d T = A * rayToPlane(worldToCamera);
        if (dist.none && inFront(T * Kinv, {0, 0, double(W - 1), double(H - 1)})) {
            // A pinhole view of a plane is one homography: let OpenCV walk it
            // (same fixed-point sampling as remap, no map in memory).
            cv::warpPerspective(table, bgr, cv::Mat(T * Kinv), o.size,
                                cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                                kBackground);
            return;
        }
        const Projective h(T);
        const float lim = float(std::max(table.cols, table.rows) + 16);
        tableMap.create(H, W, CV_32FC2);
        cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y)
                mapRays(rays.ptr<float>(y + 1) + 2, tableMap.ptr<float>(y), W, h, lim);
        });
        cv::remap(table, bgr, tableMap, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                  kBackground);
    }

    void renderMarker(int i, const cv::Matx44d& markerToCamera) {
        const int W = width(), H = height(), S = o.supersample;
        const double s = o.markerSize, halfPaper = s * (0.5 + o.quietZone);
        // Image region of the sheet: its outline sampled densely (edges bow
        // under distortion), plus a margin for the filter footprint.
        double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
        bool behind = false;
        constexpr int kSteps = 16;
        for (int side = 0; side < 4; ++side)
            for (int k = 0; k < kSteps; ++k) {
                const double t = -1 + 2.0 * k / kSteps;
                const double mx = side == 0 ? t : side == 1 ? 1 : side == 2 ? -t : -1;
                const double my = side == 0 ? 1 : side == 1 ? -t : side == 2 ? -1 : t;
                const cv::Vec4d pc =
                    markerToCamera * cv::Vec4d(mx * halfPaper, my * halfPaper, 0, 1);
                cv::Point2d q;
                if (!project({pc[0], pc[1], pc[2]}, q)) {
                    behind = true;
                    continue;
                }
                x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
                x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
            }
        int rx0, ry0, rx1, ry1;
        if (behind) {
            rx0 = 0, ry0 = 0, rx1 = W, ry1 = H;
        } else {
            rx0 = std::max(0, int(std::floor(x0)) - 2);
            ry0 = std::max(0, int(std::floor(y0)) - 2);
            rx1 = std::min(W, int(std::ceil(x1)) + 3);
            ry1 = std::min(H, int(std::ceil(y1)) + 3);
        }
        if (rx0 >= rx1 || ry0 >= ry1)
            return;
        const int rw = rx1 - rx0, rh = ry1 - ry0;

        // Texture level: the finest whose texels still cover at least one
        // sample in every direction over the whole square (the smallest
        // singular value of the marker -> image Jacobian, at its corners and
        // centre), so the bitmap is never undersampled (no aliasing; the
        // edges are as sharp as that allows, and unbiased either way).
        double minScale = 1e30; // image px per marker metre
        for (int c = 0; c < 5 && !behind; ++c) {
            const double mx = c == 4 ? 0 : (c == 1 || c == 2 ? 0.5 : -0.5) * s;
            const double my = c == 4 ? 0 : (c < 2 ? 0.5 : -0.5) * s;
            const double h = 1e-5;
            cv::Point2d q0, qx, qy;
            auto at = [&](double x, double y, cv::Point2d& q) {
                const cv::Vec4d pc = markerToCamera * cv::Vec4d(x, y, 0, 1);
                return project({pc[0], pc[1], pc[2]}, q);
            };
            if (!at(mx, my, q0) || !at(mx + h, my, qx) || !at(mx, my + h, qy))
                continue;
            const cv::Matx22d J((qx.x - q0.x) / h, (qy.x - q0.x) / h, (qx.y - q0.y) / h,
                                (qy.y - q0.y) / h);
            cv::Matx21d w;
            cv::SVD::compute(J, w, cv::SVD::NO_UV);
            minScale = std::min(minScale, w(1));
        }
        const double samplesAcross = behind ? 4096.0 : minScale * s * S * kTexelsPerSample;
        int level = 0;
        while ((1 << level) < kMaxCellTexels && cells * (2 << level) <= samplesAcross)
            ++level;
        const cv::Mat& tex = markerLevel(i, level);
        const int side = cells << level;
        const double qt = std::lround(o.quietZone * side);
        const double texel = s / side;
        const double c0 = qt + side / 2.0 - 0.5;
        const cv::Matx33d A(1 / texel, 0, c0, 0, -1 / texel, c0, 0, 0, 1);
        cv::Matx33d T = A * rayToPlane(markerToCamera);
        cv::Mat super = scratch(superBuf, rh * S, rw * S, CV_8UC2);
        // Supersample (sx, sy) of the region <-> image point (u, v).
        const cv::Matx33d fromSample(1.0 / S, 0, rx0 + 0.5 / S - 0.5, 0, 1.0 / S,
                                     ry0 + 0.5 / S - 0.5, 0, 0, 1);
        if (dist.none && inFront(T * Kinv * fromSample, {0, 0, rw * S - 1.0, rh * S - 1.0})) {
            cv::warpPerspective(tex, super, cv::Mat(T * Kinv * fromSample), super.size(),
                                cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                                cv::Scalar(0, 0));
        } else {
            remapMarker(T, tex, rx0, ry0, rw, rh, super);
        }
        composite(super, rx0, ry0, rw, rh);
    }

    /// The general path: a map of every supersample's texel, then remap.
    void remapMarker(cv::Matx33d T, const cv::Mat& tex, int rx0, int ry0, int rw, int rh,
                     cv::Mat& super) {
        const int S = o.supersample;
        // Without distortion, pixels map to texels by one homography; it
        // works on region-relative pixels so the floats keep their precision.
        if (dist.none)
            T = T * Kinv * cv::Matx33d(1, 0, rx0, 0, 1, ry0, 0, 0, 1);
        const Projective h(T);
        const float lim = float(tex.cols + 16);

        cv::Mat map = scratch(mapBuf, rh * S, rw * S, CV_32FC2);
        cv::parallel_for_(cv::Range(0, rh * S), [&](const cv::Range& r) {
            const float du = 1.0f / S, u0 = 0.5f / S - 0.5f;
            for (int sy = r.start; sy < r.end; ++sy) {
                float* m = map.ptr<float>(sy);
                const float v = (sy + 0.5f) / S - 0.5f;
                if (dist.none) {
                    mapPixels(u0, du, v, m, rw * S, h, lim);
                    continue;
                }
                for (int sx = 0; sx < rw * S; ++sx) {
                    const cv::Vec2f ray = rayAt(rx0 + u0 + sx * du, ry0 + v);
                    mapEntry(h, ray[0], ray[1], lim, m + 2 * sx);
                }
            }
        });
        cv::remap(tex, super, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                  cv::Scalar(0, 0));
    }

    /// Box-filters the supersampled sheet to pixels and lays it over the table.
    void composite(const cv::Mat& super, int rx0, int ry0, int rw, int rh) {
        const int S = o.supersample;
        cv::Mat sheet = super;
        if (S > 1) {
            sheet = scratch(areaBuf, rh, rw, CV_8UC2);
            cv::resize(super, sheet, sheet.size(), 0, 0, cv::INTER_AREA);
        }
        // Premultiplied "over": out = grey + (1 - alpha) * table.
        for (int y = 0; y < rh; ++y) {
            const cv::Vec2b* p = sheet.ptr<cv::Vec2b>(y);
            uchar* o3 = bgr.ptr<uchar>(ry0 + y) + 3 * rx0;
            for (int x = 0; x < rw; ++x) {
                const int a = p[x][1];
                if (a == 0)
                    continue;
                const int g = p[x][0], inv = 255 - a;
                for (int c = 0; c < 3; ++c)
                    o3[3 * x + c] = cv::saturate_cast<uchar>(g + (inv * o3[3 * x + c] + 127) / 255);
            }
        }
    }

    void degrade(std::int64_t index) {
        const auto& d = o.degrade;
        const int W = width(), H = height();
        if (!gain.empty()) {
            cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
                for (int y = r.start; y < r.end; ++y)
                    applyGain(bgr.ptr<uchar>(y), gain.ptr<std::uint16_t>(y), 3 * W);
            });
        }
        if (!defocusKernel.empty()) {
            cv::filter2D(bgr, tmp, -1, defocusKernel, {-1, -1}, 0, cv::BORDER_REFLECT_101);
            std::swap(bgr, tmp);
        }
        if (!motionKernel.empty()) {
            cv::filter2D(bgr, tmp, -1, motionKernel, {-1, -1}, 0, cv::BORDER_REFLECT_101);
            std::swap(bgr, tmp);
        }
        if (!noise.empty()) {
            // One noise field made at start, read at a per-frame offset.
            Rng rng = frameRng(o.seed, index, 2);
            const int ox = int(rng.next() % kNoiseTileWidth);
            const int oy = int(rng.next() % kNoiseTileHeight);
            cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
                for (int y = r.start; y < r.end; ++y) {
                    uchar* p = bgr.ptr<uchar>(y);
                    const std::int16_t* n = noise.ptr<std::int16_t>((y + oy) % kNoiseTileHeight);
                    for (int x = 0; x < W;) {
                        const int off = (x + ox) % kNoiseTileWidth;
                        const int len = std::min(W - x, kNoiseTileWidth - off);
                        addNoise(p + 3 * x, n + 3 * off, 3 * len);
                        x += len;
                    }
                }
            });
        }
        if (d.jpegQuality > 0) {
            cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, d.jpegQuality});
            cv::imdecode(jpeg, cv::IMREAD_COLOR, &bgr);
        }
    }

    cv::Matx44d sweepPose(std::int64_t index) const {
        const auto& tr = o.trajectory;
        const int m = int(index % std::int64_t(markerToWorld.size()));
        Rng rng = frameRng(o.seed, index, 1);
        const double W = width(), H = height(), margin = tr.margin;
        cv::Matx44d best = cv::Matx44d::eye();
        for (int attempt = 0; attempt < 200; ++attempt) {
            const double theta = rng.uniform(tr.angleMin, tr.angleMax);
            const double phi = rng.uniform(0, 360);
            const double widthPx = rng.uniform(tr.widthMin, tr.widthMax);
            const double roll = rng.uniform(-180, 180);
            const double du = rng.uniform(margin, W - 1 - margin);
            const double dv = rng.uniform(margin, H - 1 - margin);
            const double distance = cam.fx() * o.markerSize / widthPx;
            // Marker centred at the principal point, seen from `theta` off its normal ...
            const cv::Matx44d centred = lookAtPose({0, 0, 0}, distance, 90 - theta, phi, roll);
            // ... then the camera turns about its centre so the marker lands at (du, dv).
            cv::Vec2f ray = rayAt(du, dv);
            if (attempt == 199)
                ray = rayAt(cam.cx(), cam.cy());
            if (!std::isfinite(ray[0]))
                continue;
            cv::Vec3d r(ray[0], ray[1], 1);
            r /= cv::norm(r);
            const cv::Vec3d axis = cv::Vec3d(0, 0, 1).cross(r);
            const double sn = cv::norm(axis);
            const cv::Matx33d turn =
                sn < 1e-12 ? cv::Matx33d::eye() : axisAngle(axis / sn, std::atan2(sn, r[2]));
            const cv::Matx44d cameraFromMarker =
                makePose(turn * rotationOf(centred), turn * translationOf(centred));
            best = cameraFromMarker * invertPose(markerToWorld[m]);
            bool inside = true;
            for (int c = 0; c < 4 && inside; ++c) {
                const cv::Vec4d p =
                    cameraFromMarker * cv::Vec4d((c == 1 || c == 2 ? 0.5 : -0.5) * o.markerSize,
                                                 (c < 2 ? 0.5 : -0.5) * o.markerSize, 0, 1);
                cv::Point2d q;
                inside = project({p[0], p[1], p[2]}, q) && q.x >= margin && q.y >= margin &&
                         q.x <= W - 1 - margin && q.y <= H - 1 - margin;
            }
            if (inside)
                return best;
        }
        return best;
    }
};

SyntheticScene::SyntheticScene(SyntheticOptions options)
    : m(std::make_unique<Impl>(std::move(options))) {}
SyntheticScene::~SyntheticScene() = default;
SyntheticScene::SyntheticScene(SyntheticScene&&) noexcept = default;
SyntheticScene& SyntheticScene::operator=(SyntheticScene&&) noexcept = default;

const SyntheticOptions& SyntheticScene::options() const {
    return m->o;
}
const CameraIntrinsics& SyntheticScene::camera() const {
    return m->cam;
}
int SyntheticScene::markerCount() const {
    return int(m->markerToWorld.size());
}
const cv::Matx44d& SyntheticScene::markerToWorld(int i) const {
    return m->markerToWorld.at(i);
}
SyntheticScene::Timings SyntheticScene::lastTimings() const {
    return m->timings;
}

cv::Matx44d SyntheticScene::cameraPose(std::int64_t index) const {
    const auto& t = m->o.trajectory;
    switch (t.mode) {
    case SyntheticTrajectory::Mode::Static:
        return lookAtPose({0, 0, 0}, t.distance, t.elevation, t.azimuth, t.roll);
    case SyntheticTrajectory::Mode::Orbit: {
        const std::int64_t p = ((index % t.period) + t.period) % t.period;
        const double phase = double(p) / t.period;
        const double tri = phase < 0.5 ? 2 * phase : 2 - 2 * phase;
        const double az = t.azimuthMin + (t.azimuthMax - t.azimuthMin) * tri;
        const double el = 0.5 * (t.elevationMin + t.elevationMax) +
                          0.5 * (t.elevationMax - t.elevationMin) * std::sin(2 * kPi * phase);
        return lookAtPose({0, 0, 0}, t.distance, el, az, t.roll);
    }
    case SyntheticTrajectory::Mode::Sweep:
        return m->sweepPose(index);
    }
    return cv::Matx44d::eye();
}

GroundTruth SyntheticScene::groundTruth(const cv::Matx44d& worldToCamera) const {
    GroundTruth g;
    g.camera = m->cam;
    g.worldToCamera = worldToCamera;
    const double s = m->o.markerSize;
    const std::vector<cv::Point3d> object = {
        {-s / 2, s / 2, 0}, {s / 2, s / 2, 0}, {s / 2, -s / 2, 0}, {-s / 2, -s / 2, 0}};
    for (int i = 0; i < markerCount(); ++i) {
        MarkerTruth t;
        t.id = m->o.ids[i];
        t.size = s;
        t.markerToCamera = worldToCamera * m->markerToWorld[i];
        const cv::Matx33d R = rotationOf(t.markerToCamera);
        t.tvec = translationOf(t.markerToCamera);
        cv::Rodrigues(R, t.rvec);
        std::vector<cv::Point2d> image;
        cv::projectPoints(object, t.rvec, t.tvec, m->cam.K, m->cam.distortion, image);
        bool visible = true;
        for (int c = 0; c < 4; ++c) {
            t.corners[c] = cv::Point2f(float(image[c].x), float(image[c].y));
            const cv::Vec3d pc = R * cv::Vec3d(object[c].x, object[c].y, 0) + t.tvec;
            visible = visible && pc[2] > 0 && image[c].x >= 0 && image[c].y >= 0 &&
                      image[c].x <= m->width() - 1 && image[c].y <= m->height() - 1;
        }
        t.fullyVisible = visible;
        const double d = cv::norm(t.tvec);
        const cv::Vec3d normal(R(0, 2), R(1, 2), R(2, 2));
        t.viewAngle = std::acos(std::clamp(normal.dot(-t.tvec) / d, -1.0, 1.0)) * 180 / kPi;
        t.apparentWidth = m->cam.fx() * s / d;
        g.markers.push_back(t);
    }
    return g;
}

void SyntheticScene::render(std::int64_t index, Frame& frame) {
    render(cameraPose(index), index, frame);
}

void SyntheticScene::render(const cv::Matx44d& worldToCamera, std::int64_t index, Frame& frame) {
    const double t0 = nowSeconds();
    Impl& s = *m;
    s.renderTable(worldToCamera);
    const double t1 = nowSeconds();
    for (int i = 0; i < markerCount(); ++i)
        s.renderMarker(i, worldToCamera * s.markerToWorld[i]);
    const double t2 = nowSeconds();
    s.degrade(index);
    const double t3 = nowSeconds();
    if (s.o.pixelFormat == PixelFormat::BGR) {
        s.bgr.copyTo(frame.pixels);
        frame.format = PixelFormat::BGR;
    } else {
        Frame bgrFrame;
        bgrFrame.pixels = s.bgr;
        bgrFrame.size = s.o.size;
        convertFrame(bgrFrame, s.o.pixelFormat, frame);
    }
    frame.size = s.o.size;
    frame.index = index;
    frame.origin = "synthetic";
    frame.timestamp = nowSeconds();
    frame.mediaTime = double(index) / s.o.fps;
    frame.truth = groundTruth(worldToCamera);
    const double t4 = nowSeconds();
    s.timings = {1e3 * (t1 - t0), 1e3 * (t2 - t1), 1e3 * (t3 - t2), 1e3 * (t4 - t3),
                 1e3 * (t4 - t0)};
}

} // namespace te
