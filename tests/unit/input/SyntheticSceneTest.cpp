#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace {

te::SyntheticOptions clean(cv::Size size = {1280, 720}) {
    te::SyntheticOptions o;
    o.size = size;
    o.degrade.noise = 0;
    o.degrade.gradient = 0;
    return o;
}

struct Detection {
    std::vector<int> ids;
    std::vector<std::vector<cv::Point2f>> corners;
};

Detection detect(const cv::Mat& image, const std::string& dictionary, bool subpix) {
    Detection d;
    auto params = cv::aruco::DetectorParameters::create();
    if (subpix)
        params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    cv::aruco::detectMarkers(image, te::arucoDictionary(dictionary), d.corners, d.ids, params);
    return d;
}

/// Largest distance between detected corners and the truth for `id`, or -1.
double cornerError(const Detection& d, const te::MarkerTruth& t) {
    for (std::size_t i = 0; i < d.ids.size(); ++i) {
        if (d.ids[i] != t.id)
            continue;
        double e = 0;
        for (int c = 0; c < 4; ++c)
            e = std::max(e, double(cv::norm(d.corners[i][c] - t.corners[c])));
        return e;
    }
    return -1;
}

TEST(SyntheticScene, DetectorFindsMarkersWhereTheTruthSays) {
    auto o = clean();
    o.ids = {3, 17, 42, 99};
    o.trajectory.mode = te::SyntheticTrajectory::Mode::Static;
    o.trajectory.distance = 0.4;
    te::SyntheticScene scene(o);
    te::Frame f;
    for (double elevation : {90.0, 60.0}) {
        auto pose = te::lookAtPose({0, 0, 0}, 0.4, elevation, -80, 10);
        scene.render(pose, 0, f);
        ASSERT_TRUE(f.truth);
        const Detection d = detect(f.pixels, o.dictionary, true);
        ASSERT_EQ(d.ids.size(), 4u) << "elevation " << elevation;
        for (const auto& t : f.truth->markers) {
            ASSERT_TRUE(t.fullyVisible);
            const double e = cornerError(d, t);
            EXPECT_GE(e, 0) << "marker " << t.id << " not found";
            EXPECT_LT(e, 1.0) << "marker " << t.id << " elevation " << elevation;
        }
    }
}

TEST(SyntheticScene, DeterministicForASeed) {
    auto o = te::SyntheticOptions{};
    o.size = {640, 360};
    o.degrade.jpegQuality = 80;
    o.degrade.motionBlur = 3;
    te::SyntheticScene a(o), b(o);
    te::Frame fa, fb;
    for (int i : {0, 5, 1}) {
        a.render(i, fa);
        b.render(i, fb);
        EXPECT_EQ(cv::norm(fa.pixels, fb.pixels, cv::NORM_INF), 0) << "frame " << i;
    }
    // Rendering frame 5 again (after others) gives the same bytes.
    te::Frame again;
    a.render(5, again);
    b.render(5, fb);
    EXPECT_EQ(cv::norm(again.pixels, fb.pixels, cv::NORM_INF), 0);
    o.seed = 2;
    te::SyntheticScene c(o);
    te::Frame fc;
    c.render(5, fc);
    EXPECT_GT(cv::norm(fc.pixels, fb.pixels, cv::NORM_INF), 0);
}

double sampleGray(const cv::Mat& g, double x, double y) {
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int yy, int xx) { return double(g.at<uchar>(yy, xx)); };
    return (at(y0, x0) * (1 - fx) + at(y0, x0 + 1) * fx) * (1 - fy) +
           (at(y0 + 1, x0) * (1 - fx) + at(y0 + 1, x0 + 1) * fx) * fy;
}

/// Projects marker point (mx, my) of `t` with the scene camera.
cv::Point2d projectMarkerPoint(const te::GroundTruth& g, const te::MarkerTruth& t, double mx,
                               double my) {
    std::vector<cv::Point3d> p{{mx, my, 0}};
    std::vector<cv::Point2d> q;
    cv::projectPoints(p, t.rvec, t.tvec, g.camera.K, g.camera.distortion, q);
    return q[0];
}

struct EdgeStats {
    double meanAbs = 0, maxAbs = 0;
    int samples = 0;
};

/// Along the four outer edges of each marker's black square, finds where the
/// image crosses half-way between ink and paper, measured along the edge
/// normal from where the truth puts the edge.
EdgeStats edgeOffsets(const te::Frame& f) {
    cv::Mat gray;
    cv::cvtColor(f.pixels, gray, cv::COLOR_BGR2GRAY);
    EdgeStats st;
    for (const auto& t : f.truth->markers) {
        const double h = t.size / 2;
        for (int side = 0; side < 4; ++side) {
            for (int k = 1; k < 20; ++k) {
                const double a = -0.6 * h + 1.2 * h * k / 20.0; // stay away from corners
                double mx, my, nx, ny;                          // edge point, outward normal
                switch (side) {
                case 0:
                    mx = a, my = h, nx = 0, ny = 1;
                    break;
                case 1:
                    mx = h, my = a, nx = 1, ny = 0;
                    break;
                case 2:
                    mx = a, my = -h, nx = 0, ny = -1;
                    break;
                default:
                    mx = -h, my = a, nx = -1, ny = 0;
                    break;
                }
                const cv::Point2d q = projectMarkerPoint(*f.truth, t, mx, my);
                const cv::Point2d q2 =
                    projectMarkerPoint(*f.truth, t, mx + nx * 1e-4, my + ny * 1e-4);
                cv::Point2d n = q2 - q;
                n /= cv::norm(n);
                const cv::Point2d e =
                    projectMarkerPoint(*f.truth, t, mx + 1e-4 * ny, my - 1e-4 * nx) - q;
                // Ink and paper levels well inside and outside the edge.
                const double ink = sampleGray(gray, q.x - 4 * n.x, q.y - 4 * n.y);
                const double paper = sampleGray(gray, q.x + 4 * n.x, q.y + 4 * n.y);
                const double mid = 0.5 * (ink + paper);
                // Area estimate: integrating the normalised profile across the
                // edge gives the ink's extent, exact for area-sampled pixels
                // (a 50 % crossing of interpolated pixels is biased by the
                // sub-pixel phase of sharp edges).
                double inkLength = 0;
                constexpr double kStep = 0.01;
                for (double s = -4 + kStep / 2; s < 4; s += kStep) {
                    const double v = sampleGray(gray, q.x + s * n.x, q.y + s * n.y);
                    inkLength += std::clamp((paper - v) / (paper - ink), -0.5, 1.5) * kStep;
                }
                const double found = inkLength - 4; // edge position along n, from the truth
                (void)mid;
                (void)e;
                st.meanAbs += std::abs(found);
                st.maxAbs = std::max(st.maxAbs, std::abs(found));
                ++st.samples;
            }
        }
    }
    st.meanAbs /= std::max(1, st.samples);
    return st;
}

} // namespace

TEST(SyntheticScene, CornersAgreeWithAnIndependentRender) {
    // The same marker drawn by cv::warpPerspective at 8x8 samples per pixel
    // from the truth corners: cornerSubPix must land at the same places on
    // both images (its own bias cancels out).
    auto o = clean({640, 360});
    o.ids = {3};
    te::SyntheticScene scene(o);
    te::Frame f;
    scene.render(te::lookAtPose({0, 0, 0}, 0.17, 60, -80, 10), 0, f);
    const auto& t = f.truth->markers[0];
    ASSERT_TRUE(t.fullyVisible);
    constexpr int kSide = 8 * 100, kQuiet = kSide / 4, kSS = 8;
    cv::Mat bits;
    cv::aruco::drawMarker(te::arucoDictionary(o.dictionary), 3, kSide, bits, 1);
    cv::Mat tex(kSide + 2 * kQuiet, kSide + 2 * kQuiet, CV_8U, cv::Scalar(235));
    bits.copyTo(tex(cv::Rect(kQuiet, kQuiet, kSide, kSide)));
    tex.setTo(22, tex == 0);
    const float a = kQuiet - 0.5f, b = kQuiet + kSide - 0.5f;
    const std::vector<cv::Point2f> src{{a, a}, {b, a}, {b, b}, {a, b}};
    std::vector<cv::Point2f> dst;
    for (const auto& c : t.corners)
        dst.push_back({(c.x + 0.5f) * kSS - 0.5f, (c.y + 0.5f) * kSS - 0.5f});
    cv::Mat big, ref, gray;
    cv::warpPerspective(tex, big, cv::getPerspectiveTransform(src, dst), o.size * kSS,
                        cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(100));
    cv::resize(big, ref, o.size, 0, 0, cv::INTER_AREA);
    cv::cvtColor(f.pixels, gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> onRender(t.corners.begin(), t.corners.end()), onRef = onRender;
    const cv::TermCriteria stop(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 100, 1e-4);
    cv::cornerSubPix(gray, onRender, {5, 5}, {-1, -1}, stop);
    cv::cornerSubPix(ref, onRef, {5, 5}, {-1, -1}, stop);
    for (int c = 0; c < 4; ++c)
        EXPECT_LT(cv::norm(onRender[c] - onRef[c]), 0.1) << "corner " << c;
}

TEST(SyntheticScene, EdgesLieWhereTheGroundTruthPutsThem) {
    // A large marker, no degradations: the rendered ink/paper boundary must
    // sit on the projected edge of the black square.
    for (bool distorted : {false, true}) {
        auto o = clean({1280, 720});
        o.ids = {5};
        if (distorted)
            o.distortion = {-0.28, 0.09, 0.001, -0.0015, 0};
        te::SyntheticScene scene(o);
        te::Frame f;
        for (const auto& pose : {te::lookAtPose({0, 0, 0}, 0.12, 90, -90, 17),
                                 te::lookAtPose({0.02, 0.01, 0}, 0.14, 40, -60, -5)}) {
            scene.render(pose, 0, f);
            ASSERT_TRUE(f.truth->markers[0].fullyVisible);
            const EdgeStats st = edgeOffsets(f);
            EXPECT_LT(st.meanAbs, 0.025) << (distorted ? "distorted" : "pinhole");
            EXPECT_LT(st.maxAbs, 0.08) << (distorted ? "distorted" : "pinhole");
            std::cout << (distorted ? "distorted" : "pinhole") << " edge offset mean " << st.meanAbs
                      << " max " << st.maxAbs << " px over " << st.samples << " samples\n";
        }
    }
}

TEST(SyntheticScene, SweepCoversTheRequestedViewingAnglesAndWidths) {
    te::SyntheticOptions o;
    o.ids = {1, 2, 3};
    o.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
    o.distortion = {-0.1, 0.02, 0, 0, 0};
    te::SyntheticScene scene(o);
    double minAngle = 90, maxAngle = 0, minWidth = 1e9, maxWidth = 0;
    for (int i = 0; i < 300; ++i) {
        const te::GroundTruth g = scene.groundTruth(scene.cameraPose(i));
        const te::MarkerTruth& t = g.markers[i % 3]; // the marker this frame is about
        ASSERT_TRUE(t.fullyVisible) << "frame " << i;
        for (const auto& c : t.corners) {
            EXPECT_GE(c.x, o.trajectory.margin - 1e-3);
            EXPECT_LE(c.y, o.size.height - 1 - o.trajectory.margin + 1e-3);
        }
        EXPECT_GE(t.viewAngle, 10 - 1e-6);
        EXPECT_LE(t.viewAngle, 60 + 1e-6);
        EXPECT_GE(t.apparentWidth, 60 - 1e-6);
        EXPECT_LE(t.apparentWidth, 400 + 1e-6);
        minAngle = std::min(minAngle, t.viewAngle), maxAngle = std::max(maxAngle, t.viewAngle);
        minWidth = std::min(minWidth, t.apparentWidth),
        maxWidth = std::max(maxWidth, t.apparentWidth);
    }
    // The whole range is covered, not just a corner of it.
    EXPECT_LT(minAngle, 13);
    EXPECT_GT(maxAngle, 57);
    EXPECT_LT(minWidth, 75);
    EXPECT_GT(maxWidth, 385);
}

TEST(SyntheticScene, SweepFramesAreDetectable) {
    auto o = clean({1920, 1080});
    o.ids = {7};
    o.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
    te::SyntheticScene scene(o);
    te::Frame f;
    for (int i = 0; i < 4; ++i) {
        scene.render(i, f);
        const Detection d = detect(f.pixels, o.dictionary, true);
        ASSERT_EQ(d.ids.size(), 1u) << "frame " << i;
        EXPECT_LT(cornerError(d, f.truth->markers[0]), 1.0) << "frame " << i;
    }
}

TEST(SyntheticScene, RendersYuvFrames) {
    auto o = clean({640, 360});
    te::SyntheticScene bgrScene(o);
    o.pixelFormat = te::PixelFormat::NV21;
    te::SyntheticScene nv21Scene(o);
    te::Frame bgr, nv21, back;
    bgrScene.render(3, bgr);
    nv21Scene.render(3, nv21);
    EXPECT_EQ(nv21.format, te::PixelFormat::NV21);
    EXPECT_EQ(nv21.size, cv::Size(640, 360));
    EXPECT_EQ(nv21.pixels.size(), cv::Size(640, 540));
    ASSERT_TRUE(nv21.truth);
    te::convertFrame(nv21, te::PixelFormat::BGR, back);
    // 4:2:0 loses chroma detail; the image must still be the same picture.
    cv::Mat diff;
    cv::absdiff(back.pixels, bgr.pixels, diff);
    EXPECT_LT(cv::mean(diff)[0], 4.0);
}

TEST(SyntheticScene, RejectsBadOptionsNamingTheKey) {
    auto expectError = [](te::SyntheticOptions o, const std::string& needle) {
        try {
            te::SyntheticScene s(o);
            ADD_FAILURE() << "no error for " << needle;
        } catch (const te::Error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    te::SyntheticOptions o;
    o.ids = {300};
    expectError(o, "input.synthetic.ids: id 300 is not in DICT_6X6_250");
    o = {};
    o.dictionary = "DICT_9X9_1";
    expectError(o, "unknown ArUco dictionary 'DICT_9X9_1'");
    o = {};
    o.layout = te::SyntheticOptions::Layout::Positions;
    o.positions = {0, 0};
    expectError(o, "input.synthetic.positions: needs x, y, rotation");
    o = {};
    o.positions = {0.44, 0, 0, -0.1, 0, 0};
    o.layout = te::SyntheticOptions::Layout::Positions;
    expectError(o, "does not fit on the 0.9 x 0.6 m table");
    o = {};
    o.calibrationFile = "/nonexistent/camera.yml";
    expectError(o, "input.synthetic.camera.calibrationfile: cannot open '/nonexistent/camera.yml'");
    o = {};
    o.pixelFormat = te::PixelFormat::NV21;
    o.size = {641, 360};
    expectError(o, "4:2:0 formats need an even width and height");
}
