// No false ids with the defaults: every ArUco dictionary (aruco backend) and
// every AprilTag family (apriltag backend) on marker-free images — the desk
// photo with its six markers painted over (its desk, box and stone; with
// DICT_4X4_50 OpenCV's default detector reads a false id 17 there), the
// ChArUco photo with its markers painted over (a chessboard, a hand), and
// generated noise and textures (bench/tracking/MarkerFree.hpp). The
// decision-margin defaults (docs/tracking.md) drop what decodes there; the
// rate with error correction raised is printed, not asserted. Also the
// aruco backend's margin itself (src/tracking/CodeMargin.hpp) and its key.
#include "MarkerFree.hpp"
#include "MovingSweep.hpp"

#include <SharedData.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/aruco.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {
namespace {

int falseIds(const std::string& backend, const std::vector<std::string>& overrides,
             const std::vector<std::pair<std::string, cv::Mat>>& imgs, std::string& where) {
    auto det = findDetectorBackend(backend).create(optionsFrom<TrackerOptions>(overrides));
    int n = 0;
    std::vector<Detection> out;
    for (const auto& [name, img] : imgs) {
        out.clear();
        det->detect(img, 0, {0, 0}, out);
        for (const auto& d : out)
            where += " " + name + ": id " + std::to_string(d.id) + ";";
        n += static_cast<int>(out.size());
    }
    return n;
}

TEST(FalsePositive, NoIdsOnMarkerFreeImagesWithDefaults) {
    const auto imgs = markerfree::images(test::findSharedData());
    int raisedAruco = 0, raisedAprilTag = 0;
    for (const auto& dict : arucoDictionaryNames()) {
        std::string where;
        EXPECT_EQ(falseIds("aruco", {"tracker.aruco.dictionary=" + dict}, imgs, where), 0)
            << dict << ":" << where;
        std::string w2;
        raisedAruco += falseIds(
            "aruco", {"tracker.aruco.dictionary=" + dict, "tracker.aruco.errorcorrectionrate=1"},
            imgs, w2);
    }
    for (const auto& fam : aprilTagFamilyNames()) {
        std::string where;
        EXPECT_EQ(falseIds("apriltag",
                           {"tracker.backend=apriltag", "tracker.apriltag.family=" + fam}, imgs,
                           where),
                  0)
            << fam << ":" << where;
        std::string w2;
        raisedAprilTag += falseIds("apriltag",
                                   {"tracker.backend=apriltag", "tracker.apriltag.family=" + fam,
                                    "tracker.apriltag.maxhamming=2"},
                                   imgs, w2);
    }
    std::cout << "false ids on " << imgs.size() << " marker-free images: aruco with "
              << "errorcorrectionrate 1 (all dictionaries): " << raisedAruco
              << "; apriltag with maxhamming 2 (all families): " << raisedAprilTag << "\n";
}

// Inside the fast search's white frame the whole image is one dark quad; the
// second look read it shrunk as a paper's outline, and a grey image with a
// white sheet in it passed as DICT_4X4_50 id 17 (frame 16 of the moving
// sweep's tilt video, seed 1: this marker). Nothing but the marker may be
// found there, nor with the sheet elsewhere.
void expectOnlyTheMarker(const std::string& dict, const std::string& backend,
                         const std::vector<std::string>& overrides) {
    const cv::Size image(1920, 1080);
    moving::Renderer renderer(dict, image);
    auto det = findDetectorBackend(backend).create(optionsFrom<TrackerOptions>(overrides));
    const std::array<cv::Point2f, 4> seen = {
        cv::Point2f(1366.9f, 500.7f), {1346.8f, 642.7f}, {1082.8f, 634.7f}, {1055.1f, 492.1f}};
    int markers = 0;
    for (const cv::Point2f shift : {cv::Point2f(0, 0), {-700, -300}, {350, 300}, {-1000, 200}}) {
        moving::State s;
        s.id = 36;
        for (int k = 0; k < 4; ++k)
            s.corners[static_cast<std::size_t>(k)] = seen[static_cast<std::size_t>(k)] + shift;
        s.fullyVisible = true;
        const cv::Mat img = renderer.render({s}, moving::Condition::Clean, 1);
        std::vector<Detection> out;
        det->detect(img, 0, {0, 0}, out);
        for (const Detection& d : out) {
            const cv::Point2f c =
                (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]) * 0.25f;
            const cv::Point2f t =
                (s.corners[0] + s.corners[1] + s.corners[2] + s.corners[3]) * 0.25f;
            EXPECT_TRUE(d.id == 36 && cv::norm(c - t) < 5)
                << dict << ", shift " << shift << ": id " << d.id << " centred at " << c;
            markers += d.id == 36;
        }
    }
    EXPECT_EQ(markers, 4) << dict;
}

// The aruco backend, and the AprilTag fast detector, which pads with white
// itself.
TEST(FalsePositive, WhiteFrameOutlineIsNoMarker) {
    expectOnlyTheMarker("DICT_4X4_50", "aruco", {"tracker.aruco.dictionary=DICT_4X4_50"});
    expectOnlyTheMarker("DICT_APRILTAG_36h11", "apriltag",
                        {"tracker.backend=apriltag", "tracker.apriltag.family=tag36h11"});
}

// The aruco backend's decision margin (src/tracking/CodeMargin.hpp): a
// clean marker reads with every cell far from the threshold; one cell
// painted near the threshold (still read right, or corrected) brings it
// down, and the default minimum drops it while 0 keeps it.
struct Painted {
    cv::Mat img;
    cv::Rect cell; // image pixels of data cell (2, 3)
};

Painted drawn(const std::string& dict, int id) {
    const auto d = arucoDictionary(dict);
    const int cells = d->markerSize + 2, cellPx = 16;
    cv::Mat m;
    cv::aruco::drawMarker(d, id, cells * cellPx, m, 1);
    Painted p{cv::Mat(320, 320, CV_8UC1, cv::Scalar(205)), {}};
    m.copyTo(p.img(cv::Rect(80, 70, m.cols, m.rows)));
    p.cell = cv::Rect(80 + 3 * cellPx, 70 + 4 * cellPx, cellPx, cellPx);
    return p;
}

std::vector<Detection> arucoFinds(const cv::Mat& img, const std::string& dict,
                                  const std::string& minMargin, std::vector<std::string> o = {}) {
    o.push_back("tracker.aruco.dictionary=" + dict);
    if (!minMargin.empty())
        o.push_back("tracker.aruco.mindecisionmargin=" + minMargin);
    std::vector<Detection> out;
    findDetectorBackend("aruco")
        .create(optionsFrom<TrackerOptions>(o))
        ->detect(img, 0, {0, 0}, out);
    return out;
}

TEST(DecisionMargin, CleanMarkerIsSureAGreyCellIsNot) {
    for (const char* dict : {"DICT_4X4_50", "DICT_6X6_250"}) {
        Painted p = drawn(dict, 7);
        auto clean = arucoFinds(p.img, dict, "");
        ASSERT_EQ(clean.size(), 1u) << dict;
        EXPECT_EQ(clean[0].id, 7);
        EXPECT_GT(clean[0].decisionMargin, 0.9f) << dict;
        EXPECT_EQ(clean[0].hamming, 0) << dict;
        // The cell's grey moved to just on its side of the threshold
        // (margin about 0.1: still read right).
        const bool white = p.img.at<uchar>(p.cell.y + 8, p.cell.x + 8) > 128;
        p.img(p.cell).setTo(cv::Scalar(white ? 140 : 115));
        auto kept = arucoFinds(p.img, dict, "0");
        ASSERT_EQ(kept.size(), 1u) << dict << ": with the minimum off";
        EXPECT_EQ(kept[0].id, 7);
        EXPECT_LT(kept[0].decisionMargin, 0.2f) << dict;
        EXPECT_EQ(kept[0].hamming, 0) << dict;
        // A 4x4 code read with no bit corrected still comes by chance (3 in
        // 1000 random patterns): the default minimum drops it. A 6x6 one
        // does not (1.5e-8): tracker.aruco.rarecodemargin keeps it.
        const bool rare = std::string(dict) == "DICT_6X6_250";
        EXPECT_EQ(arucoFinds(p.img, dict, "").size(), rare ? 1u : 0u)
            << dict << ": with the default minimum";
        EXPECT_TRUE(arucoFinds(p.img, dict, "", {"tracker.aruco.rarecodemargin=0.25"}).empty())
            << dict << ": with the full minimum for rare codes too";
        // Blur and noise lower the margin, but not to where it is dropped.
        Painted q = drawn(dict, 7);
        cv::GaussianBlur(q.img, q.img, cv::Size(0, 0), 1.5);
        cv::Mat n(q.img.size(), CV_16SC1);
        cv::RNG(3).fill(n, cv::RNG::NORMAL, 0, 6);
        cv::Mat f;
        q.img.convertTo(f, CV_16SC1);
        f += n;
        f.convertTo(q.img, CV_8UC1);
        auto degraded = arucoFinds(q.img, dict, "");
        ASSERT_EQ(degraded.size(), 1u) << dict << ": blurred and noisy";
        EXPECT_LT(degraded[0].decisionMargin, clean[0].decisionMargin) << dict;
    }
}

// The margin a read needs by the chance of its code (one in a million):
// DICT_6X6_250 up to 1 bit corrected, DICT_7X7_1000 up to 3,
// DICT_APRILTAG_36h11 none; 4x4 and 5x5 codes always need the full margin.
TEST(DecisionMargin, RareCodesNeedLess) {
    auto need = [](const std::string& dict, int hamming, std::vector<std::string> o = {}) {
        o.push_back("tracker.aruco.dictionary=" + dict);
        return arucoRequiredMargin(optionsFrom<TrackerOptions>(o).aruco, hamming);
    };
    EXPECT_DOUBLE_EQ(need("DICT_4X4_50", 0), 0.25);
    EXPECT_DOUBLE_EQ(need("DICT_5X5_100", 0), 0.25);
    EXPECT_DOUBLE_EQ(need("DICT_6X6_250", 0), 0.02);
    EXPECT_DOUBLE_EQ(need("DICT_6X6_250", 1), 0.02);
    EXPECT_DOUBLE_EQ(need("DICT_6X6_250", 2), 0.25);
    EXPECT_DOUBLE_EQ(need("DICT_7X7_1000", 3), 0.02);
    EXPECT_DOUBLE_EQ(need("DICT_7X7_1000", 4), 0.25);
    EXPECT_DOUBLE_EQ(need("DICT_APRILTAG_36h11", 0), 0.02);
    EXPECT_DOUBLE_EQ(need("DICT_APRILTAG_36h11", 1), 0.25);
    // Never more than the minimum, and the user's value where it is lower.
    EXPECT_DOUBLE_EQ(need("DICT_6X6_250", 0, {"tracker.aruco.mindecisionmargin=0.01"}), 0.01);
    EXPECT_DOUBLE_EQ(need("DICT_6X6_250", 0, {"tracker.aruco.rarecodemargin=0.1"}), 0.1);
}

TEST(DecisionMargin, BorderCellNearTheThresholdLowersTheMargin) {
    Painted p = drawn("DICT_6X6_250", 7);
    p.img(cv::Rect(80 + 16 * 3, 70, 16, 16)).setTo(cv::Scalar(115));
    auto kept = arucoFinds(p.img, "DICT_6X6_250", "0");
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_LT(kept[0].decisionMargin, 0.2f);
}

// tracker.aruco.detectinverted: a white-on-black marker reads as surely as
// the printed one, so the default minimum keeps it.
TEST(DecisionMargin, InvertedMarkerKeepsItsMargin) {
    for (const char* dict : {"DICT_4X4_50", "DICT_6X6_250"}) {
        // In a 640x480 frame (a VGA camera's): the fast search's scale is
        // set for markers of 16 px and more there.
        Painted p = drawn(dict, 7);
        cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(205));
        p.img.copyTo(frame(cv::Rect(100, 60, p.img.cols, p.img.rows)));
        cv::Mat inverted = 255 - frame;
        std::vector<Detection> out;
        findDetectorBackend("aruco")
            .create(optionsFrom<TrackerOptions>({std::string("tracker.aruco.dictionary=") + dict,
                                                 "tracker.aruco.detectinverted=true"}))
            ->detect(inverted, 0, {0, 0}, out);
        ASSERT_EQ(out.size(), 1u) << dict;
        EXPECT_EQ(out[0].id, 7);
        EXPECT_GT(out[0].decisionMargin, 0.9f) << dict;
    }
}

std::string optionsError(const std::vector<std::string>& o) {
    try {
        optionsFrom<TrackerOptions>(o);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(DecisionMargin, BadValuesAreRejectedNamingTheKey) {
    using ::testing::HasSubstr;
    for (const char* v : {"1.5", "-0.1", "high"}) {
        const std::string e = optionsError({std::string("tracker.aruco.mindecisionmargin=") + v});
        EXPECT_THAT(e, HasSubstr("tracker.aruco.mindecisionmargin")) << v;
    }
    EXPECT_THAT(optionsError({"tracker.aruco.mindecisionmargin=1.5"}),
                HasSubstr("must be between 0 and 1"));
    EXPECT_THAT(optionsError({"tracker.aruco.rarecodemargin=2"}),
                HasSubstr("tracker.aruco.rarecodemargin"));
    EXPECT_THAT(optionsError({"tracker.apriltag.mindecisionmargin=-3"}),
                HasSubstr("tracker.apriltag.mindecisionmargin"));
    EXPECT_THAT(optionsError({"tracker.apriltag.mindecisionmargin=-3"}),
                HasSubstr("must be between -1 and 255"));
}

} // namespace
} // namespace te
