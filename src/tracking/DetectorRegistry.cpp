#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>

namespace te {

// One declaration per backend listed in src/tracking/CMakeLists.txt.
#define TE_DETECTOR_BACKEND(name) DetectorBackend name##DetectorBackend();
#include "DetectorBackends.inc"
#undef TE_DETECTOR_BACKEND

void MarkerDetector::checkBoard(const BoardDefinition& /*board*/) const {
    throw Error("tracker.board: this detector (" + markerSet() +
                ") does not report the ids of an OpenCV dictionary, which a board needs");
}

const std::vector<DetectorBackend>& detectorBackends() {
    // Built once, never changed: the list is fixed when the library is built.
    static const std::vector<DetectorBackend> all = [] {
        std::vector<DetectorBackend> list;
#define TE_DETECTOR_BACKEND(name) list.push_back(name##DetectorBackend());
#include "DetectorBackends.inc"
#undef TE_DETECTOR_BACKEND
        return list;
    }();
    return all;
}

std::vector<std::string> detectorBackendNames() {
    std::vector<std::string> names;
    for (const DetectorBackend& b : detectorBackends())
        names.push_back(b.name);
    return names;
}

const DetectorBackend& findDetectorBackend(std::string_view name) {
    std::string known;
    for (const DetectorBackend& b : detectorBackends()) {
        if (b.name == name)
            return b;
        known += (known.empty() ? "" : ", ") + b.name;
    }
    throw Error("tracker.backend: unknown backend '" + std::string(name) + "'; valid: " + known);
}

} // namespace te
