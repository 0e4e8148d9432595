// SyntheticScene: validates the options, lays the markers out on the table,
// renders the table and orchestrates a frame (table, markers, degradations,
// output format, ground truth). The camera model, trajectory, marker
// rasteriser and degradations live in their own private units beside this
// one. The table loops run per texel and pixel (hence -O3 in CMakeLists.txt).
#include "Degradations.hpp"
#include "MarkerRasteriser.hpp"
#include "SceneCamera.hpp"
#include "SceneMath.hpp"
#include "Trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/input/SyntheticScene.hpp>

namespace te {
namespace {

using detail::axisAngle;
using detail::kPi;
using detail::makePose;
using detail::rad;

constexpr int kTexelsPerMetre = 2500;
const cv::Scalar kBackground(52, 48, 46); // the room beyond the table (BGR)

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

/// Map for n interleaved rays (xn, yn).
void mapRays(const float* __restrict rays, float* __restrict map, int n, detail::Projective h,
             float lim) {
    for (int x = 0; x < n; ++x)
        detail::mapEntry(h, rays[2 * x], rays[2 * x + 1], lim, map + 2 * x);
}

/// te::Error naming the input.synthetic key of the first bad option.
SyntheticOptions validated(SyntheticOptions o) {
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
        throw Error(k +
                    "trajectory.anglemin/anglemax must satisfy 0 <= min <= max < 89 degrees, got " +
                    num(t.angleMin) + ", " + num(t.angleMax));
    if (!(t.widthMin > 0 && t.widthMin <= t.widthMax))
        throw Error(k + "trajectory.widthmin/widthmax must satisfy 0 < min <= max, got " +
                    num(t.widthMin) + ", " + num(t.widthMax));
    const auto& d = o.degrade;
    if (d.noise < 0 || d.motionBlur < 0 || d.defocus < 0 || d.gradient < 0 || d.gradient >= 1)
        throw Error(k +
                    "degrade: noise, motionblur and defocus must be >= 0 and gradient in [0, 1)");
    if (d.jpegQuality < 0 || d.jpegQuality > 100)
        throw Error(k + "degrade.jpegquality must be 0 (off) .. 100, got " +
                    std::to_string(d.jpegQuality));
    return o;
}

/// Marker -> world of every marker (grid or positions); te::Error when a
/// sheet does not fit on the table.
std::vector<cv::Matx44d> layOut(const SyntheticOptions& o) {
    const int n = static_cast<int>(o.ids.size());
    std::vector<cv::Matx44d> markerToWorld;
    const double paper = o.markerSize * (1 + 2 * o.quietZone);
    if (o.layout == SyntheticOptions::Layout::Positions) {
        if (o.positions.size() != 3 * o.ids.size())
            throw Error("input.synthetic.positions: needs x, y, rotation for each of the " +
                        std::to_string(n) + " markers (" + std::to_string(3 * n) +
                        " numbers), got " + std::to_string(o.positions.size()));
        for (int i = 0; i < n; ++i) {
            const cv::Matx33d R = axisAngle({0, 0, 1}, rad(o.positions[3 * i + 2]));
            markerToWorld.push_back(makePose(R, {o.positions[3 * i], o.positions[3 * i + 1], 0}));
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
            const cv::Vec4d p((c == 1 || c == 2 ? 0.5 : -0.5) * paper, (c < 2 ? 0.5 : -0.5) * paper,
                              0, 1);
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
    return markerToWorld;
}

/// The table's BGR texture, kTexelsPerMetre.
void buildTable(const SyntheticOptions& o, cv::Mat& table) {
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
                table.at<cv::Vec3b>(y, x) =
                    cv::Vec3b(cv::saturate_cast<uchar>(150 * v), cv::saturate_cast<uchar>(155 * v),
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
                const double ring = 0.5 + 0.5 * sinTurns(inPlank / 55.0 + 1.6 * wr[x] + phase[p]);
                const double v = shade * (0.78 + 0.16 * ring * ring + 0.06 * fr[x]);
                for (int c = 0; c < 3; ++c)
                    out[3 * x + c] = cv::saturate_cast<uchar>(base[c] * v);
            }
        }
    });
}

} // namespace

struct SyntheticScene::Impl {
    SyntheticOptions o;
    detail::SceneCamera camera;
    detail::MarkerRasteriser markers;
    std::vector<cv::Matx44d> markerToWorld;
    detail::Trajectory trajectory;
    detail::Degradations degradations;
    cv::Mat table; // BGR texture, kTexelsPerMetre

    // Per-frame buffers.
    cv::Mat tableMap, bgr;
    Timings timings;

    // In this order: options, camera, marker ids, layout (the order the
    // errors are reported in).
    explicit Impl(SyntheticOptions opts)
        : o(validated(std::move(opts))), camera(o), markers(o, camera), markerToWorld(layOut(o)),
          trajectory(o, camera, markerToWorld), degradations(o.degrade, o.size, o.seed) {
        buildTable(o, table);
    }

    int width() const { return o.size.width; }
    int height() const { return o.size.height; }

    void renderTable(const cv::Matx44d& worldToCamera) {
        const int W = width(), H = height();
        const double tpm = kTexelsPerMetre;
        const cv::Matx33d& Kinv = camera.Kinv();
        // World metres -> texel coordinates (texel centres at integers).
        const cv::Matx33d A(tpm, 0, o.tableWidth / 2 * tpm - 0.5, 0, -tpm,
                            o.tableHeight / 2 * tpm - 0.5, 0, 0, 1);
        const cv::Matx33d T = A * detail::rayToPlane(worldToCamera);
        if (camera.distortion().none &&
            detail::inFront(T * Kinv, {0, 0, double(W - 1), double(H - 1)})) {
            // A pinhole view of a plane is one homography: let OpenCV walk it
            // (same fixed-point sampling as remap, no map in memory).
            cv::warpPerspective(table, bgr, cv::Mat(T * Kinv), o.size,
                                cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                                kBackground);
            return;
        }
        const detail::Projective h(T);
        const float lim = float(std::max(table.cols, table.rows) + 16);
        const cv::Mat& rays = camera.rays();
        tableMap.create(H, W, CV_32FC2);
        cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y)
                mapRays(rays.ptr<float>(y + 1) + 2, tableMap.ptr<float>(y), W, h, lim);
        });
        cv::remap(table, bgr, tableMap, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                  kBackground);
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
    return m->camera.intrinsics();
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
    return m->trajectory.pose(index);
}

GroundTruth SyntheticScene::groundTruth(const cv::Matx44d& worldToCamera) const {
    const CameraIntrinsics& cam = m->camera.intrinsics();
    GroundTruth g;
    g.camera = cam;
    g.worldToCamera = worldToCamera;
    const double s = m->o.markerSize;
    const std::vector<cv::Point3d> object = {
        {-s / 2, s / 2, 0}, {s / 2, s / 2, 0}, {s / 2, -s / 2, 0}, {-s / 2, -s / 2, 0}};
    for (int i = 0; i < markerCount(); ++i) {
        MarkerTruth t;
        t.id = m->o.ids[i];
        t.size = s;
        t.markerToCamera = worldToCamera * m->markerToWorld[i];
        const cv::Matx33d R = detail::rotationOf(t.markerToCamera);
        t.tvec = detail::translationOf(t.markerToCamera);
        cv::Rodrigues(R, t.rvec);
        std::vector<cv::Point2d> image;
        cv::projectPoints(object, t.rvec, t.tvec, cam.K, cam.distortion, image);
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
        t.apparentWidth = cam.fx() * s / d;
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
        s.markers.render(i, worldToCamera * s.markerToWorld[i], s.bgr);
    const double t2 = nowSeconds();
    s.degradations.apply(s.bgr, index);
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
