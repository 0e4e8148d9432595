// AprilTagBackend: MarkerDetector on the AprilTag 3 C library. Owns the
// detector and the family (freed in the destructor); frames are wrapped as
// image_u8_t without copying. Corners are mapped to the ArUco order and
// pixel convention (see AprilTagBackend.cpp).
#pragma once

#include "MarkerDetector.hpp"

#include <thirdeye/tracking/TrackerOptions.hpp>

struct apriltag_detector;
struct apriltag_family;

namespace te {

class AprilTagBackend final : public MarkerDetector {
public:
    explicit AprilTagBackend(const AprilTagOptions& options);
    ~AprilTagBackend() override;
    AprilTagBackend(const AprilTagBackend&) = delete;
    AprilTagBackend& operator=(const AprilTagBackend&) = delete;

    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override;
    int idCount() const override;

private:
    AprilTagOptions m_options;
    apriltag_family* m_family = nullptr;
    void (*m_destroyFamily)(apriltag_family*) = nullptr;
    apriltag_detector* m_detector = nullptr;
};

} // namespace te
