#include "OutputFolder.hpp"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>
#include <thirdeye/calib/CalibrationJob.hpp>
#include <thirdeye/calib/CameraFile.hpp>
#include <thirdeye/calib/ImageList.hpp>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>

namespace te {
namespace {

std::string viewLine(const ViewReport& v) {
    if (!v.used())
        return "rejected: " + v.reason;
    char buf[160];
    if (v.edgeWidth >= 0)
        std::snprintf(buf, sizeof buf, "accepted, %d corners, edge width %.1f px", v.corners,
                      v.edgeWidth);
    else
        std::snprintf(buf, sizeof buf,
                      "accepted, %d corners (sharpness not measured: no 3x3 block)", v.corners);
    return buf;
}

void collectImages(const CalibrationJob& job, Calibrator& cal) {
    const auto files = listImages(job.input.images);
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string name = files[i].filename().string();
        const std::string tag =
            "[" + std::to_string(i + 1) + "/" + std::to_string(files.size()) + "] " + name + ": ";
        // One bad file rejects that view, not the calibration (bounded, checked decode).
        cv::Mat img;
        if (const std::string why = readImageFile(files[i], cv::IMREAD_COLOR, img); !why.empty()) {
            const auto& v = cal.addUnreadable(name, "cannot be read as an image: " + why);
            logInfo("calibrate: " + tag + viewLine(v));
            continue;
        }
        logInfo("calibrate: " + tag + viewLine(cal.addView(img, name)));
    }
}

void collectVideo(const CalibrationJob& job, Calibrator& cal) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(job.input.video, ec))
        throw Error("video '" + job.input.video + "': no such file");
    // FFmpeg reads nearly every file; OpenCV's own reader covers MJPEG AVI
    // without it. (Letting OpenCV try every backend also asks gphoto2 to
    // look for cameras, slowly and leaking memory.)
    cv::VideoCapture cap;
    for (int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG})
        if (cap.open(job.input.video, api))
            break;
    if (!cap.isOpened())
        throw Error("video '" + job.input.video +
                    "': cannot be opened (not a video format OpenCV can read)");
    const int frames = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT));
    const int step =
        job.input.frameStep > 0 ? job.input.frameStep : std::max(1, frames > 0 ? frames / 300 : 10);
    logInfo("calibrate: video '" + job.input.video +
            "': " + (frames > 0 ? std::to_string(frames) + " frames, " : std::string()) +
            "examining every " + std::to_string(step) + (step == 1 ? "st" : "th") + " frame");
    cv::Mat frame;
    int examined = 0;
    for (int index = 0;; ++index) {
        if (index % step != 0) {
            if (!cap.grab())
                break;
            continue;
        }
        if (!cap.read(frame) || frame.empty())
            break;
        const std::string name = "frame " + std::to_string(index);
        const auto& v = cal.addView(frame, name);
        // Only accepted views are worth a line each; rejections are counted.
        if (v.used())
            logInfo("calibrate: " + name + (frames > 0 ? "/" + std::to_string(frames) : "") + ": " +
                    viewLine(v) + " (" + std::to_string(cal.acceptedViews()) + " views)");
        else
            logDebug("calibrate: " + name + ": " + viewLine(v));
        if (++examined % 50 == 0 && !v.used()) // a sign of life between accepted views
            logInfo("calibrate: " + name + (frames > 0 ? "/" + std::to_string(frames) : "") + ": " +
                    std::to_string(examined) + " frames examined, " +
                    std::to_string(cal.acceptedViews()) + " views so far");
        if (cal.acceptedViews() >= job.input.maxViews) {
            logInfo("calibrate: " + std::to_string(job.input.maxViews) +
                    " views accepted (--max-views); stopping");
            break;
        }
    }
    if (cal.views().empty())
        throw Error("video '" + job.input.video + "': no frame could be read");
}

void collectCamera(const CalibrationJob& job, Calibrator& cal) {
    cv::VideoCapture cap(job.input.camera);
    if (!cap.isOpened())
        throw Error("camera " + std::to_string(job.input.camera) +
                    ": cannot be opened; check that it is connected and not used by another "
                    "program, or calibrate from images or --video");
    logInfo("calibrate: camera " + std::to_string(job.input.camera) +
            ": show the board from "
            "different places and angles; collecting up to " +
            std::to_string(job.input.maxViews) + " views for " +
            std::to_string(static_cast<int>(job.input.duration)) + " s");
    const double start = nowSeconds();
    double last = -1e9;
    cv::Mat frame;
    int index = 0;
    while (nowSeconds() - start < job.input.duration && cal.acceptedViews() < job.input.maxViews) {
        if (!cap.read(frame) || frame.empty())
            throw Error("camera " + std::to_string(job.input.camera) +
                        ": stopped delivering frames");
        ++index;
        if (nowSeconds() - last < job.input.interval)
            continue;
        last = nowSeconds();
        const auto& v = cal.addView(frame, "camera frame " + std::to_string(index));
        if (v.used())
            logInfo("calibrate: view " + std::to_string(cal.acceptedViews()) + ": " + viewLine(v) +
                    "; " + cal.coverage().advice());
    }
}

} // namespace

std::filesystem::path coverageImagePath(const CalibrationJob& job) {
    if (!job.coverageImage.empty())
        return job.coverageImage;
    std::filesystem::path p = job.output;
    p.replace_extension();
    p += ".coverage.png";
    return p;
}

std::filesystem::path reportPath(const CalibrationJob& job) {
    if (!job.report.empty())
        return job.report;
    std::filesystem::path p = job.output;
    p.replace_extension();
    p += ".report.json";
    return p;
}

std::string calibrationReportJson(const CalibrationResult& r, const CalibrationJob& job) {
    using json = nlohmann::ordered_json; // fields in the documented order
    // -1 in the structs means "not measured": null here.
    const auto orNull = [](double v) { return v < 0 ? json(nullptr) : json(v); };
    json views = json::array();
    std::map<std::string, int> rejected; // status name -> views
    for (const ViewReport& v : r.views) {
        json j = {
            {"name", v.name},          {"used", v.used()},     {"status", toString(v.status)},
            {"reason", v.reason},      {"corners", v.corners}, {"edgeWidth", orNull(v.edgeWidth)},
            {"error", orNull(v.error)}};
        if (v.status == ViewReport::Status::LargerGrid)
            j["largerGrid"] = {v.largerGrid.width, v.largerGrid.height};
        views.push_back(std::move(j));
        if (!v.used())
            ++rejected[toString(v.status)];
    }
    const CalibrationPattern& p = r.pattern;
    json pattern = {{"type", toString(p.type)},
                    {"size", {p.size.width, p.size.height}},
                    {"squareSize", p.squareSize}};
    if (p.type == PatternType::Charuco) {
        pattern["markerSize"] = p.markerSize;
        pattern["dictionary"] = p.dictionary;
    }
    std::vector<double> distortion;
    for (int i = 0; i < static_cast<int>(r.camera.distortion.total()); ++i)
        distortion.push_back(r.camera.distortion.at<double>(i));
    const CoverageReport& c = r.coverage;
    const json j = {{"version", 1},
                    {"cameraFile", job.output.string()},
                    {"coverageImage", coverageImagePath(job).string()},
                    {"calibrationTime", r.calibrationTime},
                    {"pattern", pattern},
                    {"imageSize", {r.camera.imageSize.width, r.camera.imageSize.height}},
                    {"viewsOffered", r.views.size()},
                    {"viewsUsed", r.usedViews},
                    {"viewsRejected", static_cast<int>(r.views.size()) - r.usedViews},
                    {"rejectedBy", rejected},
                    {"rms", r.rms},
                    {"fits", r.fits},
                    {"flags", r.flags},
                    {"intrinsics",
                     {{"fx", r.camera.fx()},
                      {"fy", r.camera.fy()},
                      {"cx", r.camera.cx()},
                      {"cy", r.camera.cy()},
                      {"distortion", distortion}}},
                    {"coverage",
                     {{"fraction", c.fraction()},
                      {"cellsHit", c.cellsHit()},
                      {"grid", {c.grid().width, c.grid().height}},
                      {"emptyRegions", c.emptyRegions()},
                      {"sparseRegions", c.sparseRegions()},
                      {"advice", c.advice()}}},
                    {"views", views}};
    return j.dump(2) + "\n";
}

CalibrationResult runCalibration(const CalibrationJob& job) {
    if (job.output.empty())
        throw Error("no output file given; name the camera file with -o camera.yml");
    checkCameraFileName(job.output);
    requireOutputFolder(job.output, "output");
    const std::filesystem::path coveragePath = coverageImagePath(job);
    requireOutputFolder(coveragePath, "coverage image");
    requireOutputFolder(reportPath(job), "report");

    const int sources = (!job.input.images.empty() ? 1 : 0) + (!job.input.video.empty() ? 1 : 0) +
                        (job.input.camera >= 0 ? 1 : 0);
    if (sources == 0)
        throw Error("no images found: give image files, a folder or a quoted glob, or --video "
                    "FILE, or --camera INDEX");
    if (sources > 1)
        throw Error("give only one source: images, --video or --camera");
    if (job.input.maxViews < 1)
        throw Error("--max-views must be at least 1");

    CalibratorOptions options = job.calibrator;
    if (options.minMotion < 0)
        options.minMotion = job.input.images.empty() ? 0.02 : 0.0;
    Calibrator cal(options);
    logInfo("calibrate: looking for a " + options.pattern.describe());
    if (!job.input.images.empty())
        collectImages(job, cal);
    else if (!job.input.video.empty())
        collectVideo(job, cal);
    else
        collectCamera(job, cal);

    logInfo("calibrate: " + std::to_string(cal.acceptedViews()) + " of " +
            std::to_string(cal.views().size()) + " views accepted");
    CalibrationResult result = cal.calibrate();

    for (const auto& v : result.views) {
        char buf[200];
        if (v.used())
            std::snprintf(buf, sizeof buf, "  %-24s %6.3f px", v.name.c_str(), v.error);
        else
            std::snprintf(buf, sizeof buf, "  %-24s not used: %s", v.name.c_str(),
                          v.reason.c_str());
        logInfo(std::string("calibrate:") + buf);
    }
    char summary[240];
    std::snprintf(summary, sizeof summary,
                  "calibrate: %d views, RMS reprojection error %.3f px; fx %.2f fy %.2f cx %.2f "
                  "cy %.2f",
                  result.usedViews, result.rms, result.camera.fx(), result.camera.fy(),
                  result.camera.cx(), result.camera.cy());
    logInfo(summary);
    if (result.rms > 1.0)
        logWarning("calibrate: RMS reprojection error " + std::to_string(result.rms) +
                   " px is high (good calibrations reach 0.1-0.5 px): check that the pattern "
                   "options match the printed board and that it lies flat");
    logInfo("calibrate: " + result.coverage.summary() + "; " + result.coverage.advice());

    AtomicFiles out;
    out.add(job.output, cameraFileText(result, job.output));
    std::vector<uchar> png;
    if (!cv::imencode(".png", result.coverage.render(), png))
        throw Error("coverage image '" + coveragePath.string() + "': PNG encoding failed");
    out.add(coveragePath, std::string(png.begin(), png.end()));
    out.add(reportPath(job), calibrationReportJson(result, job));
    out.commit();
    return result;
}

} // namespace te
