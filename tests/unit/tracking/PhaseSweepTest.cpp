// The pixel-phase sweep, sampled (bench_tracking_phase runs it whole): the
// default aruco settings must find every marker OpenCV's default
// detectMarkers finds, wherever it falls on the pixel grid; also the
// reproductions of issue 12 and markers on paper with a narrow quiet zone.
#include "PhaseSweep.hpp"

#include <gtest/gtest.h>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {
namespace {

std::unique_ptr<MarkerDetector> arucoDetector(const std::string& dict,
                                              std::vector<std::string> more = {}) {
    more.push_back("tracker.aruco.dictionary=" + dict);
    return findDetectorBackend("aruco").create(optionsFrom<TrackerOptions>(more));
}

std::vector<Detection> openCvDefault(const cv::Mat& img, const std::string& dict) {
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(img, cv::aruco::getPredefinedDictionary(arucoDictionaryId(dict)),
                             corners, ids, cv::aruco::DetectorParameters::create());
    std::vector<Detection> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        Detection d;
        d.id = ids[i];
        for (int k = 0; k < 4; ++k)
            d.corners[static_cast<std::size_t>(k)] = corners[i][static_cast<std::size_t>(k)];
        out.push_back(d);
    }
    return out;
}

// Issue 12: DICT_4X4_50 id 0 drawn at 102 px, pasted axis-aligned at
// (x, 438) into 1920x1080 grey 205 was missed at x = 293 (and every 4th x);
// a 196 px one at (958, 344) too. OpenCV 4.6 decodes ArUco3 candidates in a
// pyramid level where they have about tau_c px; the second look reads them
// at full resolution.
TEST(PhaseSweep, IssueReproductionsAreFound) {
    auto det = arucoDetector("DICT_4X4_50");
    const auto dict = arucoDictionary("DICT_4X4_50");
    struct Case {
        int side, x0, x1, y;
    };
    for (const Case c : {Case{102, 289, 297, 438}, Case{196, 955, 961, 344}}) {
        cv::Mat m;
        cv::aruco::drawMarker(dict, 0, c.side, m, 1);
        for (int x = c.x0; x <= c.x1; ++x) {
            cv::Mat img(1080, 1920, CV_8UC1, cv::Scalar(205));
            m.copyTo(img(cv::Rect(x, c.y, c.side, c.side)));
            std::vector<Detection> out;
            det->detect(img, 0, {0, 0}, out);
            ASSERT_EQ(out.size(), 1u) << c.side << " px at x = " << x;
            EXPECT_EQ(out[0].id, 0);
            // Corners on the pasted square's outer pixel edges.
            EXPECT_NEAR(out[0].corners[0].x, x - 0.5f, 0.3f) << x;
            EXPECT_NEAR(out[0].corners[0].y, c.y - 0.5f, 0.3f) << x;
            EXPECT_NEAR(out[0].corners[2].x, x + c.side - 0.5f, 0.3f) << x;
        }
    }
}

struct Tally {
    int markers = 0, teMissed = 0, cvMissed = 0, cvOnly = 0, wrong = 0;
};

std::vector<cv::Point2d> diagonalOffsets() {
    std::vector<cv::Point2d> offsets;
    for (int i = 0; i < 8; ++i)
        offsets.emplace_back(i / 8.0, ((i * 3) % 8) / 8.0);
    return offsets;
}

Tally sweepOnce(const std::string& dict, double side, sweep::Arrangement arr, sweep::Condition cond,
                const std::vector<double>& angles,
                const std::vector<cv::Point2d>& offsets = diagonalOffsets(),
                cv::Size image = {1920, 1080}, const std::vector<std::string>& more = {},
                bool report = true) {
    auto det = arucoDetector(dict, more);
    sweep::Layout l{dict, side, arr, image};
    Tally t;
    unsigned seed = 1;
    for (const auto& batch : sweep::placements(l, offsets, angles)) {
        const cv::Mat img = sweep::render(l, batch, cond, seed++);
        std::vector<Detection> te;
        det->detect(img, 0, {0, 0}, te);
        const auto cv = openCvDefault(img, dict);
        std::vector<char> a(batch.size(), 0), b(batch.size(), 0);
        for (const auto& d : te) {
            const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
            if (m < 0)
                ++t.wrong;
            else
                a[static_cast<std::size_t>(m)] = 1;
        }
        for (const auto& d : cv) {
            const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
            if (m >= 0)
                b[static_cast<std::size_t>(m)] = 1;
        }
        for (std::size_t i = 0; i < batch.size(); ++i) {
            ++t.markers;
            t.teMissed += a[i] ? 0 : 1;
            t.cvMissed += b[i] ? 0 : 1;
            if (b[i] && !a[i]) {
                ++t.cvOnly;
                if (report)
                    ADD_FAILURE() << dict << " side " << side << " " << sweep::name(arr) << " "
                                  << sweep::name(cond) << ": missed at (" << batch[i].centre.x
                                  << ", " << batch[i].centre.y << ") turned " << batch[i].angle
                                  << " deg, which OpenCV's default finds";
            }
        }
    }
    return t;
}

TEST(PhaseSweep, SampledSweepHasNoMarkerOnlyOpenCvFinds) {
    const std::vector<double> angles = {0, 5, 30, 60, 85};
    for (const char* dict : {"DICT_4X4_50", "DICT_6X6_250"})
        for (double side : {102.0, 196.0, 260.0})
            for (auto cond : {sweep::Condition::Clean, sweep::Condition::Jpeg75}) {
                const Tally t = sweepOnce(dict, side, sweep::Arrangement::Spaced, cond, angles);
                EXPECT_EQ(t.markers, 40);
                EXPECT_EQ(t.cvOnly, 0);
                EXPECT_EQ(t.wrong, 0) << dict << " " << side;
            }
}

// The smallest side the defaults promise (tracker.aruco.minmarkersize 0.025:
// 48 px at 1080p) and just above it. OpenCV 4.6 drops ArUco3 contours of
// fewer than 4 tau_c points in the downscaled image, and the promised side's
// contour is shorter than that (92 points against 96 at 48 px, fewer turned):
// before the gate was lowered every 48 px marker and the 56 px ones turned
// 20-70 degrees were lost (3332 of these 5568 markers). Offsets other than
// the benchmark's: 8x8 half-phase ones axis-aligned, 8 per angle turned.
std::vector<cv::Point2d> halfPhaseGrid() {
    std::vector<cv::Point2d> grid;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
            grid.emplace_back((i + 0.5) / 8.0, (j + 0.5) / 8.0);
    return grid;
}

std::vector<cv::Point2d> halfPhaseTurned() {
    std::vector<cv::Point2d> turned;
    for (int i = 0; i < 8; ++i)
        turned.emplace_back((i + 0.5) / 8.0, ((i * 5 + 2) % 8 + 0.5) / 8.0);
    return turned;
}

std::vector<double> everyFiveDegrees() {
    std::vector<double> angles;
    for (int a = 5; a <= 90; a += 5)
        angles.push_back(a);
    return angles;
}

TEST(PhaseSweep, SmallestPromisedSideHasNoMarkerOnlyOpenCvFinds) {
    int markers = 0, cvOnly = 0;
    auto run = [&](const char* dict, double side, sweep::Arrangement arr, sweep::Condition cond,
                   const std::vector<double>& angles, const std::vector<cv::Point2d>& offsets) {
        const Tally t = sweepOnce(dict, side, arr, cond, angles, offsets);
        markers += t.markers;
        cvOnly += t.cvOnly;
        EXPECT_EQ(t.wrong, 0) << dict << " " << side << " " << sweep::name(cond);
    };
    for (const char* dict : {"DICT_4X4_50", "DICT_7X7_1000", "DICT_APRILTAG_36h11"})
        for (double side : {48.0, 56.0})
            for (auto cond : {sweep::Condition::Clean, sweep::Condition::Blur1,
                              sweep::Condition::Noise4, sweep::Condition::Jpeg75}) {
                run(dict, side, sweep::Arrangement::Spaced, cond, {0.0}, halfPhaseGrid());
                run(dict, side, sweep::Arrangement::Spaced, cond, everyFiveDegrees(),
                    halfPhaseTurned());
            }
    // Clipped by the image border (OpenCV's 3 px border margin, checked in
    // the downscaled image, dropped some).
    for (double side : {48.0, 56.0})
        run("DICT_4X4_50", side, sweep::Arrangement::Border, sweep::Condition::Clean,
            everyFiveDegrees(), halfPhaseTurned());
    EXPECT_EQ(markers, 5280);
    EXPECT_EQ(cvOnly, 0) << "of " << markers << " markers";
}

// At 640x480 the smallest promised side is 16 px, below tau_c, so the fast
// search is not downscaled; with its one 7 px window it lost 16-24 px
// DICT_4X4_50 markers (2.7-4 px per cell) next to each other that OpenCV's
// default found, and it now searches with OpenCV's windows there. The same
// markers with the 7 px window forced show that the window is the cause
// (measured: 0 of 1296 now, 34 with one window).
// (Blurred ones are left out: there the decision margin drops some that
// OpenCV's default reads, a separate trade-off, docs/tracking.md.)
TEST(PhaseSweep, UndownscaledSearchHasNoMarkerOnlyOpenCvFinds) {
    const cv::Size vga(640, 480);
    int markers = 0, cvOnly = 0, cvOnlyOneWindow = 0;
    for (double side : {16.0, 20.0, 24.0})
        for (auto cond :
             {sweep::Condition::Clean, sweep::Condition::Noise4, sweep::Condition::Jpeg75}) {
            const Tally t = sweepOnce("DICT_4X4_50", side, sweep::Arrangement::Adjacent, cond,
                                      everyFiveDegrees(), halfPhaseTurned(), vga);
            markers += t.markers;
            cvOnly += t.cvOnly;
            EXPECT_EQ(t.wrong, 0);
            cvOnlyOneWindow += sweepOnce("DICT_4X4_50", side, sweep::Arrangement::Adjacent, cond,
                                         everyFiveDegrees(), halfPhaseTurned(), vga,
                                         {"tracker.aruco.adaptivethreshwinsizemin=7",
                                          "tracker.aruco.adaptivethreshwinsizemax=7"},
                                         false)
                                   .cvOnly;
        }
    EXPECT_EQ(cvOnly, 0) << "of " << markers << " markers (one 7 px window: " << cvOnlyOneWindow
                         << ")";
    EXPECT_GT(cvOnlyOneWindow, 0) << "the sweep no longer shows what one window loses";
}

// Blurred (sigma 1) markers of 16-24 px at 640x480, 1.8-2.7 px per cell:
// their least certain cell reads near the threshold, below the decision
// margin (0.25) that false ids need, and OpenCV's default (no margin) reads
// them. A DICT_7X7_1000 code read with 0-3 bits corrected is too rare to come
// by chance, so tracker.aruco.rarecodemargin (0.02) suffices there
// (measured here: 32 of 1152 only OpenCV finds, 279 with the full margin
// for every read; bench_tracking_phase --size 640x480: 151 -> 36 of 18048).
TEST(PhaseSweep, BlurredSmallCellsOfRareCodesAreRead) {
    const cv::Size vga(640, 480);
    int markers = 0, cvOnly = 0, cvOnlyFullMargin = 0;
    for (double side : {16.0, 19.0, 21.0, 24.0})
        for (auto arr : {sweep::Arrangement::Spaced, sweep::Arrangement::NarrowZone}) {
            const Tally t = sweepOnce("DICT_7X7_1000", side, arr, sweep::Condition::Blur1,
                                      everyFiveDegrees(), halfPhaseTurned(), vga, {}, false);
            markers += t.markers;
            cvOnly += t.cvOnly;
            EXPECT_EQ(t.wrong, 0) << side;
            cvOnlyFullMargin +=
                sweepOnce("DICT_7X7_1000", side, arr, sweep::Condition::Blur1, everyFiveDegrees(),
                          halfPhaseTurned(), vga, {"tracker.aruco.rarecodemargin=0.25"}, false)
                    .cvOnly;
        }
    EXPECT_LT(4 * cvOnly, cvOnlyFullMargin)
        << "of " << markers << " markers, " << cvOnly << " only OpenCV finds, " << cvOnlyFullMargin
        << " with the full margin for every read";
}

// Open: markers a side / 6 apart, turned so that the gap between two black
// borders is a pixel or two (or they overlap): in ArUco3's downscaled image
// the gap closes, the merged contour is no quadrilateral and both are lost,
// where OpenCV's full-resolution search separates them (measured: 9 of 288
// here; windows 3 and 7 do not help at 48 px, only a full-resolution look,
// which costs 13 ms per frame on the textured speed-bench scene when every
// merged blob is searched; docs/tracking.md).
TEST(PhaseSweep, DISABLED_SmallestPromisedSideAdjacent) {
    int cvOnly = 0;
    for (double side : {48.0, 56.0})
        cvOnly += sweepOnce("DICT_4X4_50", side, sweep::Arrangement::Adjacent,
                            sweep::Condition::Clean, everyFiveDegrees(), halfPhaseTurned())
                      .cvOnly;
    EXPECT_EQ(cvOnly, 0);
}

// White paper cut 1/8 of the side around the marker, on a darker table:
// OpenCV keeps the paper's outline and loses the marker; ThirdEye reads it.
TEST(PhaseSweep, NarrowQuietZoneIsFound) {
    for (double side : {102.0, 196.0}) {
        const Tally t = sweepOnce("DICT_4X4_50", side, sweep::Arrangement::NarrowZone,
                                  sweep::Condition::Clean, {0, 20, 45});
        // Measured: 0 of 24 (102 px) and 1 of 24 (196 px) missed; OpenCV's
        // default misses 12 of 24 at 196 px.
        EXPECT_LE(4 * t.teMissed, t.cvMissed)
            << side << " px: ThirdEye missed " << t.teMissed << ", OpenCV's default " << t.cvMissed
            << " of " << t.markers;
        EXPECT_EQ(t.wrong, 0);
    }
}

} // namespace
} // namespace te
