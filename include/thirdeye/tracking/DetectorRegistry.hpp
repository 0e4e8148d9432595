// DetectorRegistry: the detector backends `tracker.backend` can name. Each
// backend is one DetectorBackend — its name, its configuration keys (a
// group under `tracker`, declared and read through te::Binder like every
// other option) and a factory — defined in its own source file and listed
// by one line in src/tracking/CMakeLists.txt:
//
//   te_detector_backend(mine MineBackend.cpp)   # defines te::mineDetectorBackend()
//
// The list is generated at configure time (as the demos' is), so adding a
// backend edits no shared C++ file. docs/writing-a-tracker.md has a complete
// backend, compiled and tested from the page.
//
//   for (const te::DetectorBackend& b : te::detectorBackends()) std::cout << b.name;
//   auto detector = te::findDetectorBackend("aruco").create(options);
#pragma once

#include <any>
#include <memory>
#include <string>
#include <string_view>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <vector>

namespace te {

class Binder;
struct TrackerOptions;

/// One detector backend: its name, its configuration keys and its factory.
struct DetectorBackend {
    /// The value of tracker.backend that selects it.
    std::string name;
    /// Declares and reads the backend's keys: called with the `tracker`
    /// group's binder from describe(Binder&, TrackerOptions&) for every
    /// backend (so every backend's keys are in the schema). Keep the keys in
    /// a group named after the backend (`tracker.<name>.*`) and the values
    /// in backendOptions<T>(options, name) (or a built-in member). Null: no keys.
    void (*describe)(Binder& tracker, TrackerOptions& options) = nullptr;
    /// The detector for validated options (te::Error for settings that
    /// cannot work, naming the key).
    std::unique_ptr<MarkerDetector> (*create)(const TrackerOptions& options) = nullptr;
};

/// Every backend built in, in the order tracker.backend lists them.
const std::vector<DetectorBackend>& detectorBackends();
/// Their names, in that order (tracker.backend's allowed values).
std::vector<std::string> detectorBackendNames();
/// The backend called `name`; throws te::Error listing the known names.
const DetectorBackend& findDetectorBackend(std::string_view name);

} // namespace te
