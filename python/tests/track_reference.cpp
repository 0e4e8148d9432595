// The C++ side of test_cpp_parity.py: tracks synthetic frames with the C++
// API alone and prints every result with round-trip precision, one line per
// marker, so the Python module's results can be compared exactly.
//
//   te_python_track_reference <frames> [key=value ...]   # input.* / tracker.* overrides
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s <frames> [key=value ...]\n", argv[0]);
        return 2;
    }
    try {
        const long frames = std::strtol(argv[1], nullptr, 10);
        std::vector<std::string> overrides(argv + 2, argv + argc);
        te::Schema schema;
        te::declareInputParameters(schema);
        te::declareTrackerParameters(schema);
        const te::ParameterList pl = te::loadConfiguration(schema, {}, overrides);
        auto source = te::makeFrameSource(te::inputOptions(pl));
        const te::TrackerOptions options = te::trackerOptions(pl);
        std::unique_ptr<te::Tracker> tracker;
        te::Frame frame;
        for (long i = 0; i < frames && source->read(frame); ++i) {
            if (!tracker)
                tracker = te::makeTracker(options, te::CameraModel(frame.truth->camera, "truth"));
            const te::TrackingResult& r = tracker->track(frame);
            std::printf("frame %lld markers %zu board %d\n", static_cast<long long>(r.frameIndex),
                        r.markers.size(), r.board.found ? 1 : 0);
            for (const te::MarkerInfo& m : r.markers) {
                std::printf("%d", m.id);
                for (const auto& c : m.corners)
                    std::printf(" %.9g %.9g", c.x, c.y);
                for (int k = 0; k < 3; ++k)
                    std::printf(" %.17g", m.rvec[k]);
                for (int k = 0; k < 3; ++k)
                    std::printf(" %.17g", m.tvec[k]);
                std::printf(" %.17g %d\n", m.reprojectionError, m.ambiguous ? 1 : 0);
            }
        }
    } catch (const te::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
