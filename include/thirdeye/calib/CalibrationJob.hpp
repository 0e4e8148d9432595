// CalibrationJob: everything `thirdeye calibrate` does, as one call — read
// the views (image files/globs/folders, a video file or a live camera), run
// the Calibrator on each with progress and every rejection logged, fit, then
// write the camera file and, beside it, the coverage picture. Either both
// files are written or neither (a failed calibration leaves no output).
//
// Video files are sampled (every frameStep-th frame) and near-duplicate
// frames are skipped (CalibratorOptions::minMotion, 2 % of the image
// diagonal unless set); a camera is read for at most `duration` seconds or
// until maxViews views are accepted, logging after each accepted view where
// to hold the board next.
//
//   te::CalibrationJob job;
//   job.input.images = {"../shared/data/calibration/chessboard_9x6"};
//   job.output = "camera.yml";                 // + camera.coverage.png
//   te::CalibrationResult r = te::runCalibration(job);
#pragma once

#include <filesystem>
#include <string>
#include <thirdeye/calib/Calibrator.hpp>
#include <vector>

namespace te {

struct CalibrationInput {
    std::vector<std::string> images; // files, quoted globs, folders (ImageList.hpp)
    std::string video;               // a video file
    int camera = -1;                 // a camera index (cv::VideoCapture)
    int frameStep = 0;               // video: examine every n-th frame; 0: about 300 frames in all
    int maxViews = 40;               // video/camera: stop after this many accepted views
    double duration = 120;           // s, camera: stop after this long
    double interval = 0.3;           // s, camera: at most one examined frame per interval
};

struct CalibrationJob {
    CalibrationInput input;
    CalibratorOptions calibrator;        // minMotion < 0: 0 for images, 0.02 for video/camera
    std::filesystem::path output;        // .yml, .yaml, .xml or .json
    std::filesystem::path coverageImage; // empty: <output without extension>.coverage.png
};

/// The coverage picture's path for `job` (see above).
std::filesystem::path coverageImagePath(const CalibrationJob& job);

/// Runs the job; throws te::Error for bad input (no images, unopenable video
/// or camera, pattern never found, too few views, bad output path), leaving
/// no output file behind.
CalibrationResult runCalibration(const CalibrationJob& job);

} // namespace te
