#include "AprilTagFastDetector.hpp"

#include "AprilTagBackend.hpp"
#include "ArucoBackend.hpp"

#include <algorithm>
#include <opencv2/core.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>

namespace te {

namespace {
constexpr double kSearchMargin = 0.6;
// px of white around the frame (see detect()).
constexpr int kPad = 8;
} // namespace

std::string aprilTagFastDictionary(const std::string& family) {
    const auto& names = MarkerFamily::detectableAprilTagNames();
    if (std::find(names.begin(), names.end(), family) == names.end())
        return {};
    return MarkerFamily::byName(family).openCvDictionary();
}

AprilTagDetector resolveAprilTagDetector(const AprilTagOptions& o) {
    const bool has = !aprilTagFastDictionary(o.family).empty();
    switch (o.detector) {
    case AprilTagDetector::Auto:
        return has ? AprilTagDetector::Fast : AprilTagDetector::AprilTag3;
    case AprilTagDetector::Fast:
        if (!has) {
            std::string usable;
            for (const auto& n : MarkerFamily::detectableAprilTagNames())
                if (!aprilTagFastDictionary(n).empty())
                    usable += (usable.empty() ? "" : ", ") + n;
            throw Error("tracker.apriltag.detector = fast: family " + o.family +
                        " has no OpenCV dictionary for the fast search (it has " + usable +
                        "); set tracker.apriltag.detector = apriltag3 or auto");
        }
        return AprilTagDetector::Fast;
    case AprilTagDetector::AprilTag3:
        return AprilTagDetector::AprilTag3;
    }
    return AprilTagDetector::AprilTag3;
}

ArucoOptions aprilTagFastArucoOptions(const TrackerOptions& o) {
    ArucoOptions a = o.aruco;
    a.dictionary = aprilTagFastDictionary(o.apriltag.family);
    // Every AprilTag family has one black border cell (tracker.borderwidth
    // is the family's, as with AprilTag 3).
    a.borderBits = 1;
    // Search down to kSearchMargin of the promised smallest side. OpenCV 4.6
    // drops ArUco3 contours with fewer than 4 tau_c points, and a side
    // turned 45 degrees has about 1/sqrt(2) as many points as pixels of
    // length: searching to exactly minmarkersize loses every tag there at
    // that size, and tags turned 30-60 degrees below 1/sqrt(2) of it
    // (measured on the phase sweep, tag36h11 at 48 px at 1080p, 0-90 degrees
    // in 5 degree steps: 33 of 152 missed at 0.8, before aruco3Scale set
    // that gate from the turned contour). With the gate, 1.0 still lost 7
    // tags of 48 px turned 20-80 degrees, adjacent or on paper with a narrow
    // quiet zone, that AprilTag 3 found, and 0.8 lost 3 of them; 0.7 and 0.6
    // none on the whole sweep (bench_tracking_apriltag). 0.7 took 0.82-0.88x
    // the time, but at 3840x2160 (not in the sweep) it lost a 104 px tag on
    // paper with a narrow quiet zone that AprilTag 3 and 0.6 found, so 0.6
    // stays (docs/tracking.md).
    if (a.minMarkerLengthRatio < 0)
        a.minMarkerSize *= kSearchMargin;
    // One threshold window even where the search is not downscaled (the
    // aruco backend uses OpenCV's three there, for OpenCV's recall): this
    // detector's reference is AprilTag 3, and three windows made it nearly as
    // slow (1280x720 tag36h11 sweep frames: 12.2 ms per frame instead of 2.3;
    // AprilTag 3 at decimate 2 13.5).
    if (a.adaptiveThreshWinSizeMin <= 0 && a.adaptiveThreshWinSizeMax <= 0)
        a.adaptiveThreshWinSizeMin = a.adaptiveThreshWinSizeMax = kArucoFastWindow;
    // AprilTag's maxhamming h, in OpenCV's terms: identify() accepts
    // int(maxCorrectionBits * rate) bit errors, so h + 0.5 over the
    // dictionary's capability gives exactly h (capped by the capability).
    const int h = aprilTagMaxHamming(o.apriltag);
    const int capability = std::max(1, arucoDictionary(a.dictionary)->maxCorrectionBits);
    a.errorCorrectionRate = std::min(1.0, (h + 0.5) / capability);
    return a;
}

namespace {

// The aruco backend's detector with the apriltag backend's identity: the
// family's name, its ids, and board checks that name tracker.apriltag keys.
class AprilTagFastDetector final : public MarkerDetector {
public:
    explicit AprilTagFastDetector(const TrackerOptions& o)
        : m_family(o.apriltag.family), m_aruco(aprilTagFastArucoOptions(o)) {
        m_aruco.setMinFrame(kPad);
    }

    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override {
        // OpenCV's DICT_APRILTAG_* hold AprilTag's codes in AprilTag's id
        // order; its corners are already in the tracker's order (TL, TR,
        // BR, BL of the tag as OpenCV draws it), which is what
        // AprilTagBackend maps AprilTag 3's corners to. Nothing to convert.
        if (gray.empty()) {
            m_aruco.detect(gray, minSidePx, offset, out);
            return;
        }
        // ArUco drops candidates within 3 px of the (downscaled) image's
        // border; AprilTag 3 finds tags touching it. The frame is searched
        // inside a white frame of kPad px, a quiet zone for a tag at the
        // edge (phase sweep, tags touching the border and wholly inside:
        // 32 of 672 missed that AprilTag 3 at decimate 1 found without it;
        // repeating the edge pixels instead still lost blurred ones, whose
        // edge row is dark; the copy's cost was lost in the noise of
        // bench_tracking_speed). The whole frame's fast search frames it
        // itself (with at least kPad px: one copy, not two); the rest here.
        if (m_aruco.framesWhole(gray, minSidePx)) {
            m_aruco.setWhitePad(0);
            m_aruco.detect(gray, minSidePx, offset, out);
            return;
        }
        cv::copyMakeBorder(gray, m_padded, kPad, kPad, kPad, kPad, cv::BORDER_CONSTANT,
                           cv::Scalar(255));
        const auto pad = static_cast<float>(kPad);
        m_aruco.setWhitePad(kPad);
        m_aruco.detect(m_padded, minSidePx, offset - cv::Point2f(pad, pad), out);
    }
    int idCount() const override { return m_aruco.idCount(); }
    std::string markerSet() const override { return m_family; }
    void setCamera(const cv::Matx33d& K, const cv::Mat& distortion) override {
        m_aruco.setCamera(K, distortion);
    }
    void checkBoard(const BoardDefinition& b) const override {
        const std::string want = aprilTagFastDictionary(m_family);
        if (arucoDictionaryId(b.dictionary) != arucoDictionaryId(want))
            throw Error("tracker.board.dictionary (" + b.dictionary +
                        ") does not match tracker.apriltag.family (" + m_family + "): set it to " +
                        want);
    }

private:
    std::string m_family;
    ArucoBackend m_aruco;
    cv::Mat m_padded;
};

} // namespace

std::unique_ptr<MarkerDetector> makeAprilTagFastDetector(const TrackerOptions& o) {
    if (resolveAprilTagDetector(o.apriltag) != AprilTagDetector::Fast)
        throw Error("tracker.apriltag.detector: the fast detector needs a family with an OpenCV "
                    "dictionary, not " +
                    o.apriltag.family);
    return std::make_unique<AprilTagFastDetector>(o);
}

} // namespace te
