// AprilTagBackend: MarkerDetector on the AprilTag 3 C library. Owns the
// detector (freed in the destructor) and a handle on its te::MarkerFamily; frames are wrapped as
// image_u8_t without copying. Corners are mapped to the ArUco order and
// pixel convention (see AprilTagBackend.cpp).
#pragma once

#include <thirdeye/markers/MarkerFamily.hpp>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

struct apriltag_detector;
struct apriltag_family;

namespace te {

/// The bit errors corrected for `options` (maxHamming, or the family's safe
/// default when it is -1).
int aprilTagMaxHamming(const AprilTagOptions& options);

class AprilTagBackend final : public MarkerDetector {
public:
    explicit AprilTagBackend(const AprilTagOptions& options);
    ~AprilTagBackend() override;
    AprilTagBackend(const AprilTagBackend&) = delete;
    AprilTagBackend& operator=(const AprilTagBackend&) = delete;

    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override;
    int idCount() const override;
    std::string markerSet() const override;
    void checkBoard(const BoardDefinition& board) const override;

private:
    AprilTagOptions m_options;
    double m_minDecisionMargin = 0; // aprilTagMinDecisionMargin(m_options)
    MarkerFamily m_familyHandle;    // owns the family (shared, immutable)
    apriltag_family* m_family = nullptr;
    apriltag_detector* m_detector = nullptr;
};

} // namespace te
