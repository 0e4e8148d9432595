#include "MarkerTracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/Pose.hpp>

namespace te {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string typeName(int type) {
    const int depth = CV_MAT_DEPTH(type), cn = CV_MAT_CN(type);
    const char* d = depth == CV_8U ? "8U" : depth == CV_16U ? "16U" : depth == CV_32F ? "32F" : "?";
    return std::string("CV_") + d + "C" + std::to_string(cn);
}

// The image size a frame describes, also for hand-made frames without `size`.
cv::Size imageSizeOf(const Frame& f) {
    if (f.size.width > 0 && f.size.height > 0)
        return f.size;
    return imageSizeOfStorage(f.format, f.pixels.size());
}

} // namespace

MarkerTracker::MarkerTracker(const TrackerOptions& options, CameraModel camera,
                             std::unique_ptr<MarkerDetector> detector)
    : m_options(options), m_baseCamera(std::move(camera)), m_camera(m_baseCamera),
      m_detector(std::move(detector)), m_boardFilter(options.filter) {
    if (!(options.patternWidth > 0))
        throw Error("tracker.patternwidth: must be > 0 (the side of a marker's black square)");
    if (options.board.type != BoardType::None) {
        const BoardDefinition& b = options.board;
        m_detector->checkBoard(b);
        m_board = makeBoard(b, "tracker.board");
        // cv::aruco::Board has no virtual functions in OpenCV 4.6: no dynamic_cast;
        // makeBoard made a CharucoBoard for this type.
        if (b.type == BoardType::Charuco)
            m_charuco = m_board.staticCast<cv::aruco::CharucoBoard>();
        m_boardFromCv = boardFromOpenCv(b, *m_board);
        m_isBoardId.assign(static_cast<std::size_t>(std::max(m_detector->idCount(), 1)), 0);
        for (int id : m_board->ids)
            if (id >= 0 && id < static_cast<int>(m_isBoardId.size()))
                m_isBoardId[static_cast<std::size_t>(id)] = 1;
    }
    for (int id : options.ids)
        if (id < 0 || id >= m_detector->idCount())
            throw Error("tracker.ids: id " + std::to_string(id) + " does not exist in " +
                        m_detector->markerSet() + " (ids 0.." +
                        std::to_string(m_detector->idCount() - 1) + ")");
    // A model without a size (a calibration file without image_width/height)
    // gets one from the first frame.
    if (m_baseCamera.imageSize().width > 0)
        updateCamera(m_baseCamera.imageSize());
}

void MarkerTracker::reset() {
    m_tracks.clear();
    m_boardSeenBefore = false;
    m_boardLastSeen = -1000000;
    m_boardFilter.reset();
    m_forceFull = true;
    m_sinceFull = 0;
}

glm::mat4 MarkerTracker::projectionMatrix() const {
    return m_camera.projectionMatrix(m_options.nearPlane, m_options.farPlane);
}

void MarkerTracker::updateCamera(cv::Size size) {
    m_camera = m_baseCamera.scaledTo(size);
    m_K = cv::Mat(m_camera.intrinsics().K).clone();
    m_D = m_camera.intrinsics().distortion.clone();
    m_detector->setCamera(m_camera.intrinsics().K, m_D);
}

const cv::Mat& MarkerTracker::grayOf(const Frame& f, cv::Size size) {
    const int want = storageType(f.format);
    if (f.pixels.type() != want)
        throw Error("tracker: frame " + std::to_string(f.index) + " of '" + f.origin +
                    "' says format " + toString(f.format) + " but its pixels are " +
                    typeName(f.pixels.type()) + " (expected " + typeName(want) + ")");
    const cv::Size storage = storageSize(f.format, size);
    if (f.pixels.cols != storage.width || f.pixels.rows != storage.height)
        throw Error("tracker: frame " + std::to_string(f.index) + " of '" + f.origin + "' (" +
                    toString(f.format) + ", " + std::to_string(size.width) + "x" +
                    std::to_string(size.height) + ") has pixels of " +
                    std::to_string(f.pixels.cols) + "x" + std::to_string(f.pixels.rows) +
                    ", expected " + std::to_string(storage.width) + "x" +
                    std::to_string(storage.height));
    switch (f.format) {
    case PixelFormat::GRAY:
        return f.pixels;
    case PixelFormat::NV21:
    case PixelFormat::NV12:
    case PixelFormat::I420:
        // The luma plane is on top: detection needs nothing else.
        m_grayView = f.pixels.rowRange(0, size.height);
        return m_grayView;
    case PixelFormat::YUYV:
        cv::cvtColor(f.pixels, m_grayBuffer, cv::COLOR_YUV2GRAY_YUY2);
        break;
#if defined(__wasm_simd128__)
    // OpenCV's colour-to-grey deinterleaves channels with loads that WASM
    // SIMD emulates by shuffles (3.2 ms of a 1080p frame in Chromium);
    // ThirdEye's conversion has a WASM SIMD kernel (src/input/ConvertWasm.hpp)
    // and gives the same bytes (the input tests compare it with cvtColor).
    case PixelFormat::BGR:
    case PixelFormat::RGB:
    case PixelFormat::BGRA:
    case PixelFormat::RGBA: {
        // Pixels only (convertFrame would also copy the frame's metadata,
        // its ground truth, every frame), of `size` (a hand-made frame may
        // leave f.size empty).
        Frame colour;
        colour.pixels = f.pixels;
        colour.format = f.format;
        colour.size = size;
        m_grayFrame.format = PixelFormat::GRAY;
        m_grayFrame.pixels.create(size, CV_8UC1);
        detail::convertRows(colour, m_grayFrame, 0, size.height);
        return m_grayFrame.pixels;
    }
#else
    case PixelFormat::BGR:
        cv::cvtColor(f.pixels, m_grayBuffer, cv::COLOR_BGR2GRAY);
        break;
    case PixelFormat::RGB:
        cv::cvtColor(f.pixels, m_grayBuffer, cv::COLOR_RGB2GRAY);
        break;
    case PixelFormat::BGRA:
        cv::cvtColor(f.pixels, m_grayBuffer, cv::COLOR_BGRA2GRAY);
        break;
    case PixelFormat::RGBA:
        cv::cvtColor(f.pixels, m_grayBuffer, cv::COLOR_RGBA2GRAY);
        break;
#endif
    }
    return m_grayBuffer;
}

MarkerTracker::Track& MarkerTracker::trackFor(int id) {
    for (Track& t : m_tracks)
        if (t.id == id)
            return t;
    Track t;
    t.id = id;
    t.filter = OneEuroPoseFilter(m_options.filter);
    m_tracks.push_back(t);
    return m_tracks.back();
}

bool MarkerTracker::reported(int id) const {
    return m_options.ids.empty() ||
           std::find(m_options.ids.begin(), m_options.ids.end(), id) != m_options.ids.end();
}

const TrackingResult& MarkerTracker::track(const Frame& frame) {
    ++m_frameCount;
    m_result.frameIndex = frame.index;
    m_result.markers.clear();
    m_result.board = BoardPose{};
    m_result.detectMs = m_result.poseMs = 0;
    m_result.fullSearch = true;
    if (frame.empty()) {
        // End of a stream or a dropped frame: nothing to find, and the next
        // frame cannot rely on this one.
        m_forceFull = true;
        return m_result;
    }
    const cv::Size size = imageSizeOf(frame);
    if (size != m_camera.imageSize())
        updateCamera(size);
    const cv::Mat& gray = grayOf(frame, size);

    // Full search, or only near the markers of the previous frame.
    bool haveRecent = false;
    for (const Track& t : m_tracks)
        haveRecent = haveRecent || t.lastSeen == m_frameCount - 1;
    bool full = !m_options.video.enabled || m_forceFull || !haveRecent;
    if (!full && ++m_sinceFull >= m_options.video.fullSearchInterval)
        full = true;
    if (full)
        m_sinceFull = 0;
    m_forceFull = false;
    m_result.fullSearch = full;

    const auto t0 = std::chrono::steady_clock::now();
    m_result.fullSearch = detect(gray, full);
    m_result.detectMs = msSince(t0);

    const auto t1 = std::chrono::steady_clock::now();
    for (const Detection& d : m_detections) {
        if (!reported(d.id)) {
            // Not reported, but followed, so the fast path still searches
            // near it (it may be part of the board).
            trackFor(d.id).seen(d.corners, m_frameCount);
            continue;
        }
        m_result.markers.emplace_back();
        if (!solveMarker(d, m_result.markers.back()))
            m_result.markers.pop_back();
    }
    // Filters run on media time, so a file gives the same poses every run.
    if (m_board)
        estimateBoard(gray, frame.mediaTime);
    for (MarkerInfo& m : m_result.markers)
        finishMarker(m, frame.mediaTime);
    m_result.poseMs = msSince(t1);
    return m_result;
}

int MarkerTracker::solvePlanar(int flags, std::array<PoseSolution, 2>& out) {
    m_rvecs.clear();
    m_tvecs.clear();
    int n = 0;
    try {
        n = cv::solvePnPGeneric(m_obj, m_img, m_K, m_D, m_rvecs, m_tvecs, false,
                                static_cast<cv::SolvePnPMethod>(flags));
    } catch (const cv::Exception&) {
        return 0; // degenerate corners (e.g. collapsed quad): no pose
    }
    n = std::min(n, 2);
    for (int i = 0; i < n; ++i) {
        PoseSolution& s = out[static_cast<std::size_t>(i)];
        s.rvec = cv::Vec3d(m_rvecs[static_cast<std::size_t>(i)].reshape(1, 3));
        s.tvec = cv::Vec3d(m_tvecs[static_cast<std::size_t>(i)].reshape(1, 3));
        cv::projectPoints(m_obj, s.rvec, s.tvec, m_K, m_D, m_projected);
        double sum = 0;
        for (std::size_t k = 0; k < m_img.size(); ++k) {
            const cv::Point2f e = m_projected[k] - m_img[k];
            sum += e.dot(e);
        }
        s.reprojectionError = std::sqrt(sum / static_cast<double>(m_img.size()));
    }
    if (n == 2 && out[1].reprojectionError < out[0].reprojectionError)
        std::swap(out[0], out[1]);
    return n;
}

bool MarkerTracker::isAmbiguous(const std::array<PoseSolution, 2>& s, int count) const {
    if (count < 2)
        return false;
    const double e0 = s[0].reprojectionError, e1 = s[1].reprojectionError;
    return e1 <= 1e-12 || e0 / e1 >= m_options.pose.ambiguityRatio;
}

int MarkerTracker::choose(const std::array<PoseSolution, 2>& s, int count, bool ambiguous,
                          const cv::Vec3d* reference) const {
    if (count < 2 || !ambiguous || !reference)
        return 0;
    // Keep the solution nearest the reference: a marker seen head-on must
    // not flip between its two mirror poses from one frame to the next.
    return rotationAngleDeg(s[1].rvec, *reference) < rotationAngleDeg(s[0].rvec, *reference) ? 1
                                                                                             : 0;
}

bool MarkerTracker::solveMarker(const Detection& d, MarkerInfo& m) {
    m = MarkerInfo{};
    m.id = d.id;
    m.corners = d.corners;
    m.hamming = d.hamming;
    m.decisionMargin = d.decisionMargin;
    // Centre: intersection of the diagonals 0-2 and 1-3 (the projective centre).
    const cv::Point2f p = d.corners[0], r = d.corners[2] - d.corners[0];
    const cv::Point2f q = d.corners[1], s = d.corners[3] - d.corners[1];
    const float den = r.x * s.y - r.y * s.x;
    if (std::abs(den) > 1e-9f) {
        const cv::Point2f qp = q - p;
        m.center = p + ((qp.x * s.y - qp.y * s.x) / den) * r;
    } else {
        m.center = (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]) * 0.25f;
    }
    const auto obj = markerObjectPoints(m_options.patternWidth);
    m_obj.assign(obj.begin(), obj.end());
    m_img.assign(d.corners.begin(), d.corners.end());
    m.solutionCount = solvePlanar(cv::SOLVEPNP_IPPE_SQUARE, m.solutions);
    if (m.solutionCount == 0)
        return false; // degenerate quad: no pose, not reported
    m.ambiguous = isAmbiguous(m.solutions, m.solutionCount);
    return true;
}

void MarkerTracker::finishMarker(MarkerInfo& m, double time) {
    Track& t = trackFor(m.id);
    const bool duplicate = t.lastSeen == m_frameCount; // same id twice in one frame
    const bool recent = !duplicate && m_frameCount - t.lastSeen <= m_options.filter.resetAfter + 1;
    // What an ambiguous pose should agree with: the board's rotation (a
    // board marker's axes are the board's), else this id's previous pose.
    const bool onBoard = m_result.board.found && m.id >= 0 &&
                         m.id < static_cast<int>(m_isBoardId.size()) &&
                         m_isBoardId[static_cast<std::size_t>(m.id)];
    const cv::Vec3d* reference = onBoard ? &m_boardRvec : (recent || duplicate) ? &t.rvec : nullptr;
    m.chosen = choose(m.solutions, m.solutionCount, m.ambiguous, reference);
    const PoseSolution& s = m.solutions[static_cast<std::size_t>(m.chosen)];
    m.rvec = s.rvec;
    m.tvec = s.tvec;
    m.reprojectionError = s.reprojectionError;
    if (!duplicate) {
        t.rvec = s.rvec;
        t.tvec = s.tvec;
        if (m_options.filter.enabled) {
            if (!recent)
                t.filter.reset();
            t.filter.apply(time, m.rvec, m.tvec);
            m.filtered = true;
        }
        t.seen(m.corners, m_frameCount);
    }
    m.modelMatrix = modelMatrixFromPose(m.rvec, m.tvec);
}

std::unique_ptr<Tracker> makeTracker(const TrackerOptions& options, CameraModel camera) {
    return makeTracker(options, std::move(camera),
                       findDetectorBackend(options.backend).create(options));
}

std::unique_ptr<Tracker> makeTracker(const TrackerOptions& options, CameraModel camera,
                                     std::unique_ptr<MarkerDetector> detector) {
    if (!detector)
        throw Error("makeTracker: no detector");
    return std::make_unique<MarkerTracker>(options, std::move(camera), std::move(detector));
}

} // namespace te
