// tracker.aruco.dictionary = auto and the DictionaryProbe behind it: the
// dictionary of synthetic 4x4 and AprilTag 36h11 scenes is found, a lone
// decode chooses nothing, and marker-free frames keep the tracker searching.
#include "TrackingTestUtil.hpp"

#include <SharedData.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DictionaryProbe.hpp>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
namespace {

using ::testing::HasSubstr;

SyntheticOptions scene(const std::string& dictionary, std::vector<int> ids) {
    SyntheticOptions o;
    o.size = {640, 480};
    o.pixelFormat = PixelFormat::GRAY;
    o.dictionary = dictionary;
    o.ids = std::move(ids);
    o.trajectory.mode = SyntheticTrajectory::Mode::Static;
    return o;
}

std::set<int> idsOf(const std::vector<MarkerInfo>& ms) {
    std::set<int> s;
    for (const auto& m : ms)
        s.insert(m.id);
    return s;
}

// The probe names the smallest dictionary of a family holding the ids: that
// relies on OpenCV's smaller dictionaries being the first codes of the largest.
TEST(DictionaryProbeTest, SmallerDictionariesArePrefixesOfTheFamily) {
    for (const char* bits : {"4X4", "5X5", "6X6", "7X7"}) {
        const auto big = arucoDictionary(std::string("DICT_") + bits + "_1000");
        for (const char* n : {"_50", "_100", "_250"}) {
            const auto d = arucoDictionary(std::string("DICT_") + bits + n);
            EXPECT_EQ(
                cv::norm(d->bytesList, big->bytesList.rowRange(0, d->bytesList.rows), cv::NORM_INF),
                0)
                << bits << n;
        }
    }
}

// Auto finds the dictionary on the first frame of a two-marker scene and
// reports its markers from that frame on.
void expectAutoFinds(const std::string& dictionary) {
    SyntheticScene s(scene(dictionary, {3, 7}));
    auto tracker = makeTracker(test::optionsWith({"tracker.aruco.dictionary=auto"}),
                               CameraModel(s.camera(), "synthetic"));
    EXPECT_EQ(tracker->markerSet(), "auto");
    Frame f;
    for (int i = 0; i < 3; ++i) {
        s.render(i, f);
        EXPECT_EQ(idsOf(tracker->findMarkers(f)), (std::set<int>{3, 7})) << dictionary << " " << i;
    }
    EXPECT_EQ(tracker->markerSet(), dictionary);
}

TEST(DictionaryProbeTest, AutoFinds4x4) {
    expectAutoFinds("DICT_4X4_50");
}

TEST(DictionaryProbeTest, AutoFindsAprilTag36h11) {
    expectAutoFinds("DICT_APRILTAG_36h11");
}

TEST(DictionaryProbeTest, AutoNamesTheSmallestDictionaryHoldingTheIds) {
    SyntheticScene s(scene("DICT_5X5_250", {4, 120}));
    DictionaryProbe probe(test::optionsWith());
    Frame f;
    s.render(0, f);
    probe.add(f);
    ASSERT_TRUE(probe.decision().has_value()) << probe.hint();
    EXPECT_EQ(probe.decision()->dictionary, "DICT_5X5_250");
    EXPECT_EQ(probe.decision()->family, "DICT_5X5_1000");
    EXPECT_EQ(probe.decision()->ids, (std::set<int>{4, 120}));
}

// One id in one frame is not enough (a false decode looks like that); the
// same id in three frames is.
TEST(DictionaryProbeTest, OneMarkerNeedsThreeFrames) {
    SyntheticScene s(scene("DICT_4X4_50", {9}));
    DictionaryProbe probe(test::optionsWith());
    Frame f;
    for (int i = 0; i < 2; ++i) {
        s.render(i, f);
        probe.add(f);
        EXPECT_FALSE(probe.decision().has_value()) << i;
    }
    EXPECT_EQ(probe.hint(), "candidates decode as DICT_4X4_50 (2 frames)");
    s.render(2, f);
    probe.add(f);
    ASSERT_TRUE(probe.decision().has_value());
    EXPECT_EQ(probe.decision()->dictionary, "DICT_4X4_50");
    EXPECT_EQ(probe.decision()->decodes, 3);
}

// Texture and noise without markers: nothing decodes, auto keeps searching.
TEST(DictionaryProbeTest, MarkerFreeFramesChooseNothing) {
    auto tracker = makeTracker(test::optionsWith({"tracker.aruco.dictionary=auto"}),
                               CameraModel::fromFieldOfView(60, {640, 480}));
    cv::RNG rng(5);
    Frame f;
    f.format = PixelFormat::GRAY;
    f.size = {640, 480};
    for (int i = 0; i < 40; ++i) {
        cv::Mat noise(480, 640, CV_8UC1);
        rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
        cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1 + i % 3);
        f.pixels = noise;
        f.index = i;
        EXPECT_TRUE(tracker->findMarkers(f).empty()) << i;
    }
    EXPECT_EQ(tracker->markerSet(), "auto");
}

// Real photos: the six DICT_6X6_250 markers of singlemarkersoriginal.jpg win
// over the false 4x4 id that image is known for; gboriginal.png's markers are
// of an old 6x6 revision that no dictionary holds, and several of its
// squares decode exactly as 4x4 codes (ids 62, 294, 431, 505) — all but one
// read unclean as 4x4 cells, so nothing is chosen.
TEST(DictionaryProbeTest, RealPhotos) {
    TE_REQUIRE_SHARED(markers, "photos/singlemarkersoriginal.jpg");
    TE_REQUIRE_SHARED(oldBoard, "photos/gboriginal.png");
    DictionaryProbe probe(test::optionsWith());
    probe.add(cv::imread(markers.string(), cv::IMREAD_GRAYSCALE));
    ASSERT_TRUE(probe.decision().has_value()) << probe.hint();
    EXPECT_EQ(probe.decision()->dictionary, "DICT_6X6_250");
    EXPECT_EQ(probe.decision()->ids, (std::set<int>{23, 40, 62, 98, 124, 203}));

    DictionaryProbe other(test::optionsWith());
    other.add(cv::imread(oldBoard.string(), cv::IMREAD_GRAYSCALE));
    EXPECT_FALSE(other.decision().has_value()) << other.hint();
    for (const DictionaryVote& v : other.votes())
        EXPECT_LE(v.ids.size(), 1u) << v.dictionary;
}

TEST(DictionaryProbeTest, AutoWithABoardIsAnError) {
    try {
        makeTracker(test::optionsWith({"tracker.aruco.dictionary=auto", "tracker.board.type=grid"}),
                    CameraModel::fromFieldOfView(60, {640, 480}));
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("tracker.aruco.dictionary = auto cannot be used with "
                                        "tracker.board"));
    }
}

} // namespace
} // namespace te
