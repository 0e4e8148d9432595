// thirdeye calibrate: camera intrinsics from photos, a video or a camera of a
// chessboard or ChArUco board (library: calib/CalibrationJob.hpp).
//   thirdeye calibrate ../shared/data/calibration/chessboard_9x6 -o camera.yml
//   thirdeye calibrate --pattern charuco --size 5x7 --square 40 --marker 20 shots/ -o cam.xml
//   thirdeye calibrate --video board.mp4 -o camera.yml
//   thirdeye calibrate --size auto shots/ -o camera.yml   (chessboard size from the views)
#include "Command.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <opencv2/calib3d.hpp>
#include <string>
#include <thirdeye/calib/CalibrationJob.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <vector>

namespace te::cli {
namespace {

// A length in mm that must be a finite number > 0 (CLI::PositiveNumber lets
// "nan" through).
const CLI::Validator kPositiveMm(
    [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0)
            return "must be a length in mm greater than 0, got '" + text + "'";
        return {};
    },
    "MM>0");

struct CalibrateArgs {
    std::vector<std::string> images;
    std::string output, video, coverageImage, report;
    int camera = -1;
    std::string pattern = "chessboard";
    std::string size;  // default by pattern
    double square = 0; // mm; default by pattern
    double marker = 20;
    std::string dictionary = "DICT_6X6_250";
    double maxEdgeWidth = 4.0;
    int minCorners = 8, minViews = 3;
    double outlierFactor = 2.0, outlierMinError = 0.5, minMotion = -1;
    int every = 0, maxViews = 40;
    double duration = 120;
    std::string coverageGrid = "12x9";
    std::vector<std::string> limits; // --set limits.KEY=VALUE
    bool fixAspect = false, zeroTangent = false, fixK3 = false, rational = false,
         fixPrincipalPoint = false, verbose = false, thorough = false;
};

cv::Size parseSize(const std::string& text, const std::string& option) {
    const auto x = text.find_first_of("xX");
    try {
        if (x != std::string::npos) {
            std::size_t a = 0, b = 0;
            const int w = std::stoi(text.substr(0, x), &a);
            const int h = std::stoi(text.substr(x + 1), &b);
            if (a == x && b == text.size() - x - 1 && w > 0 && h > 0)
                return {w, h};
        }
    } catch (const std::exception&) {
    }
    throw Error(option + " '" + text + "': give columns x rows, e.g. 9x6");
}

} // namespace

Command addCalibrateCommand(CLI::App& app) {
    auto a = std::make_shared<CalibrateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate", "Calibrate a camera from views of a chessboard or ChArUco board; writes an "
                     "OpenCV camera file (tracker.calibrationfile) and a coverage picture");
    cmd->add_option("images", a->images, "Image files, folders or quoted globs ('shots/*.jpg')");
    cmd->add_option("-o,--output", a->output, "Camera file to write: .yml, .yaml, .xml or .json")
        ->required();
    cmd->add_option("--video", a->video, "Calibrate from a video file instead of images");
    cmd->add_option("--camera", a->camera, "Calibrate from a live camera (index, e.g. 0)");
    cmd->add_option("--pattern", a->pattern, "chessboard or charuco")
        ->check(CLI::IsMember({"chessboard", "charuco"}))
        ->capture_default_str();
    cmd->add_option("--size", a->size,
                    "Chessboard: inner corners (default 9x6, a board of 10x7 squares; auto: "
                    "found from the views); ChArUco: squares (default 5x7)");
    cmd->add_option("--square", a->square,
                    "Square side in mm (default 25 for a chessboard, 40 for ChArUco)")
        ->check(kPositiveMm);
    cmd->add_option("--marker", a->marker, "ChArUco marker side in mm")
        ->capture_default_str()
        ->check(kPositiveMm);
    cmd->add_option("--dictionary", a->dictionary, "ChArUco marker dictionary")
        ->capture_default_str();
    cmd->add_option("--max-edge-width", a->maxEdgeWidth,
                    "Reject views whose board edges are blurrier than this many pixels (10-90 % "
                    "rise); 0 disables")
        ->capture_default_str();
    cmd->add_option("--min-corners", a->minCorners, "ChArUco: corners a view needs")
        ->capture_default_str();
    cmd->add_option("--min-views", a->minViews, "Views the calibration needs at least")
        ->capture_default_str();
    cmd->add_option("--outlier-factor", a->outlierFactor,
                    "Drop views whose error exceeds this many times the median and fit again; 0 "
                    "disables")
        ->capture_default_str();
    cmd->add_option("--outlier-min-error", a->outlierMinError,
                    "Never drop views with an error below this (px)")
        ->capture_default_str();
    cmd->add_option(
        "--min-motion", a->minMotion,
        "Skip views whose corners moved less than this fraction of the image "
        "diagonal from an accepted view (default: 0 for images, 0.02 for video/camera)");
    cmd->add_option("--every", a->every, "Video: examine every n-th frame (default: ~300 in all)");
    cmd->add_option("--max-views", a->maxViews, "Video/camera: stop after this many views")
        ->capture_default_str();
    cmd->add_option("--duration", a->duration, "Camera: give up after this many seconds")
        ->capture_default_str();
    cmd->add_option("--coverage-grid", a->coverageGrid,
                    "Cells (columns x rows) of the coverage measure")
        ->capture_default_str();
    cmd->add_option("--coverage-image", a->coverageImage,
                    "Coverage picture to write (default: <output>.coverage.png)");
    cmd->add_option("--report", a->report,
                    "JSON report to write (default: <output>.report.json; fields in "
                    "docs/calibration.md)");
    cmd->add_flag("--fix-aspect", a->fixAspect, "Fit fy only, fx = fy (CALIB_FIX_ASPECT_RATIO)");
    cmd->add_flag("--zero-tangent", a->zeroTangent,
                  "No tangential distortion (CALIB_ZERO_TANGENT_DIST)");
    cmd->add_flag("--fix-k3", a->fixK3, "Keep k3 = 0 (CALIB_FIX_K3), advisable with few views");
    cmd->add_flag("--rational", a->rational, "8-coefficient rational model (CALIB_RATIONAL_MODEL)");
    cmd->add_flag("--fix-principal-point", a->fixPrincipalPoint,
                  "Keep the principal point at the image centre (CALIB_FIX_PRINCIPAL_POINT)");
    cmd->add_flag("--thorough", a->thorough,
                  "Chessboard: search every view fully, also those a quick check rejects (slow "
                  "on views without a board)");
    cmd->add_flag("-v,--verbose", a->verbose, "Also log every rejected video frame");
    cmd->add_option("--set", a->limits,
                    "Raise or lower a cap on what is read: limits.KEY=VALUE, e.g. "
                    "limits.imagepixels=200000000 (docs/reliability.md; repeatable)")
        ->type_name("limits.KEY=VALUE")
        ->allow_extra_args(false);

    return {cmd, [a]() -> int {
                if (a->verbose)
                    setLogLevel(LogLevel::Debug);
                // The caps (limits.*): calibrate reads no configuration file.
                for (const auto& o : a->limits)
                    if (o.rfind("limits.", 0) != 0)
                        throw Error("--set '" + o + "': calibrate takes only limits.* keys");
                Schema schema;
                declareInputParameters(schema);
                setLimits(inputOptions(loadConfiguration(schema, {}, a->limits)).limits);
                CalibrationJob job;
                job.input.images = a->images;
                job.input.video = a->video;
                job.input.camera = a->camera;
                job.input.frameStep = a->every;
                job.input.maxViews = a->maxViews;
                job.input.duration = a->duration;
                job.output = a->output;
                job.coverageImage = a->coverageImage;
                job.report = a->report;
                CalibratorOptions& o = job.calibrator;
                const bool charuco = a->pattern == "charuco";
                o.pattern.type = charuco ? PatternType::Charuco : PatternType::Chessboard;
                if (a->size == "auto" && charuco)
                    throw Error("--size auto finds a chessboard's size only; give a ChArUco "
                                "board's squares, e.g. --size 5x7");
                o.pattern.size =
                    a->size == "auto"
                        ? cv::Size(0, 0) // found from the views (Calibrator.hpp)
                        : parseSize(a->size.empty() ? (charuco ? "5x7" : "9x6") : a->size,
                                    "--size");
                o.pattern.squareSize = (a->square > 0 ? a->square : charuco ? 40.0 : 25.0) / 1000.0;
                if (a->square < 0)
                    throw Error("--square must be > 0 (mm)");
                o.pattern.markerSize = a->marker / 1000.0;
                o.pattern.dictionary = a->dictionary;
                o.maxEdgeWidth = a->maxEdgeWidth;
                o.minCorners = a->minCorners;
                o.minViews = a->minViews;
                o.outlierFactor = a->outlierFactor;
                o.outlierMinError = a->outlierMinError;
                o.minMotion = a->minMotion;
                o.fastCheck = !a->thorough;
                o.coverageGrid = parseSize(a->coverageGrid, "--coverage-grid");
                o.flags = (a->fixAspect ? cv::CALIB_FIX_ASPECT_RATIO : 0) |
                          (a->zeroTangent ? cv::CALIB_ZERO_TANGENT_DIST : 0) |
                          (a->fixK3 ? cv::CALIB_FIX_K3 : 0) |
                          (a->rational ? cv::CALIB_RATIONAL_MODEL : 0) |
                          (a->fixPrincipalPoint ? cv::CALIB_FIX_PRINCIPAL_POINT : 0);
                const CalibrationResult r = runCalibration(job);
                std::cout << "wrote " << job.output.string() << " (RMS " << r.rms << " px, "
                          << r.usedViews << " views), " << coverageImagePath(job).string()
                          << " and " << reportPath(job).string() << '\n';
                return 0;
            }};
}

} // namespace te::cli
