// docs/writing-a-tracker.md: the example backend, compiled from the page,
// declares its keys, reads them back, and finds the synthetic scene's
// markers where the ground truth says they are.
#include <gtest/gtest.h>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
DetectorBackend plainarucoDetectorBackend(); // from the page
}

namespace {

using namespace te;

// The tracker options with the example backend's keys declared and read
// (what describe(TrackerOptions) does for a registered backend).
TrackerOptions optionsWithExample(const std::vector<std::string>& overrides) {
    const DetectorBackend backend = plainarucoDetectorBackend();
    Schema schema;
    declareTrackerParameters(schema);
    TrackerOptions defaults;
    Binder declaring = Binder::declaring(schema);
    auto tracker = declaring.scope("tracker");
    backend.describe(tracker, defaults);
    ParameterList pl;
    for (const auto& o : overrides)
        pl.applyOverride(o);
    schema.validate(pl);
    schema.applyDefaults(pl);
    TrackerOptions o = trackerOptions(pl);
    Binder reading = Binder::reading(pl);
    auto t = reading.scope("tracker");
    backend.describe(t, o);
    return o;
}

TEST(WritingATracker, ExampleBackendDeclaresItsKeys) {
    const DetectorBackend backend = plainarucoDetectorBackend();
    EXPECT_EQ(backend.name, "plainaruco");
    Schema schema;
    TrackerOptions o;
    Binder b = Binder::declaring(schema);
    auto tracker = b.scope("tracker");
    backend.describe(tracker, o);
    const ParamSpec* spec = schema.find("tracker.plainaruco.dictionary");
    ASSERT_NE(spec, nullptr);
    EXPECT_EQ(spec->defaultValue, Value("DICT_6X6_250"));
    ParameterList bad;
    bad.applyOverride("tracker.plainaruco.dictionary=DICT_9X9_1");
    try {
        schema.validate(bad);
        FAIL() << "an unknown dictionary was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tracker.plainaruco.dictionary"), std::string::npos)
            << e.what();
    }
}

TEST(WritingATracker, ExampleBackendFindsTheSyntheticMarkersWithinAPixel) {
    SyntheticOptions so;
    so.size = {960, 540};
    so.pixelFormat = PixelFormat::GRAY;
    so.dictionary = "DICT_4X4_50";
    so.ids = {3, 7};
    so.trajectory.mode = SyntheticTrajectory::Mode::Static;
    so.trajectory.distance = 0.6;
    so.trajectory.elevation = 70;
    SyntheticScene scene(so);
    Frame frame;
    scene.render(0, frame);
    ASSERT_TRUE(frame.truth);

    const TrackerOptions o = optionsWithExample({"tracker.plainaruco.dictionary=DICT_4X4_50"});
    auto detector = plainarucoDetectorBackend().create(o);
    EXPECT_EQ(detector->markerSet(), "DICT_4X4_50");
    EXPECT_EQ(detector->idCount(), 50);
    auto tracker = makeTracker(o, CameraModel(scene.camera(), "synthetic"), std::move(detector));
    const auto& found = tracker->findMarkers(frame);

    int matched = 0;
    for (const MarkerTruth& t : frame.truth->markers) {
        if (!t.fullyVisible)
            continue;
        const MarkerInfo* m = nullptr;
        for (const auto& f : found)
            if (f.id == t.id)
                m = &f;
        ASSERT_NE(m, nullptr) << "marker " << t.id << " not found";
        for (int k = 0; k < 4; ++k)
            EXPECT_LT(cv::norm(m->corners[k] - t.corners[k]), 1.0) << "marker " << t.id;
        ++matched;
    }
    EXPECT_EQ(matched, 2);
    EXPECT_EQ(found.size(), 2u);
}

TEST(WritingATracker, TheBuiltInBackendsAreRegisteredInOrder) {
    EXPECT_EQ(detectorBackendNames(), (std::vector<std::string>{"aruco", "apriltag"}));
    try {
        findDetectorBackend("nosuch");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "tracker.backend: unknown backend 'nosuch'; valid: aruco, apriltag");
    }
}

} // namespace
