// CalibrationJob: everything `thirdeye calibrate` does, as one call — read
// the views (image files/globs/folders, a video file or a live camera), run
// the Calibrator on each with progress and every rejection logged, fit, then
// write the camera file and, beside it, the coverage picture and a JSON
// report (docs/calibration.md lists its fields). Either all three files are
// written or none (a failed calibration leaves no output).
//
// Video files are sampled (every frameStep-th frame) and near-duplicate
// frames are skipped (CalibratorOptions::minMotion, 2 % of the image
// diagonal unless set); a camera is read for at most `duration` seconds or
// until maxViews views are accepted, logging after each accepted view where
// to hold the board next.
//
//   te::CalibrationJob job;
//   job.input.images = {"../shared/data/calibration/chessboard_9x6"};
//   job.output = "camera.yml";       // + camera.coverage.png, camera.report.json
//   te::CalibrationResult r = te::runCalibration(job);
#pragma once

#include <filesystem>
#include <string>
#include <thirdeye/calib/Calibrator.hpp>
#include <vector>

namespace te {

/// Where the views come from: one of images, video or camera.
struct CalibrationInput {
    std::vector<std::string> images; ///< files, quoted globs, folders (ImageList.hpp)
    std::string video;               ///< a video file
    int camera = -1;                 ///< a camera index (cv::VideoCapture)
    int frameStep = 0;     ///< video: examine every n-th frame; 0: about 300 frames in all
    int maxViews = 40;     ///< video/camera: stop after this many accepted views
    double duration = 120; ///< s, camera: stop after this long
    double interval = 0.3; ///< s, camera: at most one examined frame per interval
};

/// Everything runCalibration() needs: input, checks and fit, output paths.
struct CalibrationJob {
    CalibrationInput input;              ///< the views
    CalibratorOptions calibrator;        ///< minMotion < 0: 0 for images, 0.02 for video/camera
    std::filesystem::path output;        ///< .yml, .yaml, .xml or .json
    std::filesystem::path coverageImage; ///< empty: the output's name with .coverage.png
    std::filesystem::path report;        ///< empty: the output's name with .report.json
};

/// The coverage picture's path for `job` (see above).
std::filesystem::path coverageImagePath(const CalibrationJob& job);
/// The JSON report's path for `job` (see above).
std::filesystem::path reportPath(const CalibrationJob& job);
/// The JSON report of a finished calibration: views used and rejected with
/// their reasons, RMS and per-view errors, intrinsics, coverage (fields and
/// units in docs/calibration.md, "The JSON report"; kept stable, `version`
/// rises when one changes meaning).
std::string calibrationReportJson(const CalibrationResult& result, const CalibrationJob& job);

/// Runs the job; throws te::Error for bad input (no images, unopenable video
/// or camera, pattern never found, too few views, bad output path), leaving
/// no output file behind.
CalibrationResult runCalibration(const CalibrationJob& job);

} // namespace te
