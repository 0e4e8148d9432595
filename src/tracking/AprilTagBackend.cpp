#include "AprilTagBackend.hpp"

#include "AprilTagFastDetector.hpp"

#include <algorithm>
#include <apriltag/apriltag.h>
#include <cmath>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>

namespace te {

const std::vector<std::string>& aprilTagFamilyNames() {
    return MarkerFamily::detectableAprilTagNames();
}

namespace {

MarkerFamily detectableFamily(const std::string& name) {
    const auto& names = aprilTagFamilyNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const auto& n : names)
            list += (list.empty() ? "" : ", ") + n;
        throw Error("tracker.apriltag.family: unknown AprilTag family '" + name +
                    "'; valid names: " + list);
    }
    return MarkerFamily::byName(name);
}

} // namespace

int aprilTagMaxHamming(const AprilTagOptions& o) {
    if (o.maxHamming >= 0)
        return std::clamp(o.maxHamming, 0, 3);
    return o.family == "tag16h5" || o.family == "tag25h9" ? 0 : 1;
}

double aprilTagMinDecisionMargin(const AprilTagOptions& o) {
    if (o.minDecisionMargin >= 0)
        return o.minDecisionMargin;
    // tag16h5 (minimum Hamming distance 5) reads false ids on noise even
    // with 0 bits corrected, at margins up to 48; its true tags on the
    // benchmark's sweeps have 150 and more (contrast 205). Measured by
    // bench_tracking_margin (docs/tracking.md). The other families gave no
    // false id at their default maxhamming: AprilTag's 0 (keep all).
    return o.family == "tag16h5" ? 60.0 : 0.0;
}

AprilTagBackend::AprilTagBackend(const AprilTagOptions& options)
    : m_options(options), m_familyHandle(detectableFamily(options.family)),
      m_family(m_familyHandle.aprilTagFamily()) {
    m_detector = apriltag_detector_create();
    apriltag_detector_add_family_bits(m_detector, m_family, aprilTagMaxHamming(options));
    m_detector->quad_decimate = static_cast<float>(std::max(1.0, options.quadDecimate));
    m_detector->quad_sigma = static_cast<float>(options.quadSigma);
    m_detector->nthreads = std::max(1, options.threads);
    m_detector->refine_edges = options.refineEdges;
    m_detector->decode_sharpening = options.decodeSharpening;
    m_minDecisionMargin = aprilTagMinDecisionMargin(options);
}

AprilTagBackend::~AprilTagBackend() {
    if (m_detector)
        apriltag_detector_destroy(m_detector);
}

int AprilTagBackend::idCount() const {
    return static_cast<int>(m_family->ncodes);
}

void AprilTagBackend::detect(const cv::Mat& gray, double /*minSidePx*/, cv::Point2f offset,
                             std::vector<Detection>& out) {
    CV_Assert(gray.type() == CV_8UC1);
    if (gray.empty())
        return;
    // A view, not a copy: AprilTag only reads the pixels.
    image_u8_t im{gray.cols, gray.rows, static_cast<int32_t>(gray.step), gray.data};
    zarray_t* detections = apriltag_detector_detect(m_detector, &im);
    for (int i = 0; i < zarray_size(detections); ++i) {
        apriltag_detection_t* det = nullptr;
        zarray_get(detections, i, &det);
        if (det->decision_margin < m_minDecisionMargin)
            continue;
        Detection d;
        d.id = det->id;
        d.hamming = det->hamming;
        d.decisionMargin = det->decision_margin;
        // AprilTag wraps the corners counter-clockwise from the bottom-left
        // of its own tag image: p = BL, BR, TR, TL. OpenCV's DICT_APRILTAG_*
        // draw the same codes turned by 180 degrees, so in OpenCV's (and the
        // tracker's) orientation p = TR, TL, BL, BR: ArUco's corner k is
        // p[k ^ 1] (verified in ConventionTest). AprilTag's pixel centres are
        // at half-integers, OpenCV's at integers: subtract 0.5.
        for (int k = 0; k < 4; ++k) {
            const double* p = det->p[k ^ 1];
            d.corners[static_cast<std::size_t>(k)] =
                cv::Point2f(static_cast<float>(p[0] - 0.5) + offset.x,
                            static_cast<float>(p[1] - 0.5) + offset.y);
        }
        out.push_back(d);
    }
    apriltag_detections_destroy(detections);
}

std::string AprilTagBackend::markerSet() const {
    return m_options.family;
}

void AprilTagBackend::checkBoard(const BoardDefinition& b) const {
    // The board's DICT_APRILTAG_* dictionary must match the family.
    const std::string want = MarkerFamily::byName(m_options.family).openCvDictionary();
    if (want.empty()) {
        std::string usable;
        for (const auto& n : MarkerFamily::detectableAprilTagNames())
            if (!MarkerFamily::byName(n).openCvDictionary().empty())
                usable += (usable.empty() ? "" : ", ") + n;
        throw Error("tracker.board: boards are not available with AprilTag family " +
                    m_options.family + " (no OpenCV dictionary); use one of: " + usable);
    }
    if (arucoDictionaryId(b.dictionary) != arucoDictionaryId(want))
        throw Error("tracker.board.dictionary (" + b.dictionary +
                    ") does not match tracker.apriltag.family (" + m_options.family +
                    "): set it to " + want);
}

namespace {

void describeAprilTag(Binder& tracker, TrackerOptions& o) {
    AprilTagOptions& at = o.apriltag;
    auto ap = tracker.group("apriltag", "AprilTag backend: the fast ArUco3 search or AprilTag 3 "
                                        "(apriltag_detector_t), see detector");
    ap.field("family", &at.family, "Tag family").oneOf(aprilTagFamilyNames());
    ap.field("detector", &at.detector,
             "fast: the aruco backend's ArUco3 search with OpenCV's DICT_APRILTAG_* codes "
             "(tag16h5, tag25h9, tag36h11; about 6x faster, tuned by tracker.aruco.*); "
             "apriltag3: AprilTag 3's own detector (the keys below); auto: fast where the family "
             "has it (docs/tracking.md)");
    ap.field("quaddecimate", &at.quadDecimate,
             "Find quads at 1/n resolution (faster, slightly less accurate); decoding stays at "
             "full resolution")
        .range(1, 8);
    ap.field("quadsigma", &at.quadSigma, "Gaussian blur before segmentation; noisy images like 0.8")
        .range(0, 10)
        .unit("px");
    ap.field("threads", &at.threads, "Worker threads").range(1, 64);
    ap.field("refineedges", &at.refineEdges,
             "Snap quad edges to strong image gradients (recommended with decimation)");
    ap.field("decodesharpening", &at.decodeSharpening,
             "Sharpening of the decoded image; helps small tags")
        .range(0, 10);
    ap.field("maxhamming", &at.maxHamming,
             "Bit errors corrected when decoding (more finds damaged tags, and more false ids); "
             "-1: per family, 0 for tag16h5 and tag25h9, 1 otherwise")
        .range(-1, 3);
    ap.field("mindecisionmargin", &at.minDecisionMargin,
             "Drop detections whose decision margin (AprilTag's confidence: mean distance of "
             "the bits from the threshold) is lower; -1: per family, 60 for tag16h5 "
             "(docs/tracking.md), 0 (keep all) otherwise")
        .range(-1, 255)
        .unit("grey levels");

    if (!tracker.reading() || o.backend != "apriltag")
        return;
    // Set by the user (not the default): AprilTag 3's margin filter.
    if (resolveAprilTagDetector(at) == AprilTagDetector::Fast &&
        at.minDecisionMargin != AprilTagOptions{}.minDecisionMargin)
        logWarning("tracker.apriltag.mindecisionmargin (AprilTag 3's, in grey levels) has no "
                   "effect with the fast detector, which drops uncertain reads by "
                   "tracker.aruco.mindecisionmargin (0..1); set tracker.apriltag.detector = "
                   "apriltag3 to use it");
    if (o.threshold >= 0)
        logWarning(
            "tracker.threshold = " + std::to_string(o.threshold) +
            " has no effect: ARToolKitPlus's fixed threshold has no counterpart in the "
            "apriltag backend, which binarises adaptively (tune tracker.apriltag.quadsigma)");
    if (std::abs(o.borderWidth - 0.125) > 1e-9)
        logWarning("tracker.borderwidth has no effect with the apriltag backend: each family has "
                   "its own border");
}

} // namespace

DetectorBackend apriltagDetectorBackend() {
    return {.name = "apriltag",
            .describe = describeAprilTag,
            .create = [](const TrackerOptions& o) -> std::unique_ptr<MarkerDetector> {
                if (resolveAprilTagDetector(o.apriltag) == AprilTagDetector::Fast)
                    return makeAprilTagFastDetector(o);
                return std::make_unique<AprilTagBackend>(o.apriltag);
            }};
}

} // namespace te
