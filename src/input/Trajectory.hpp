// Where the synthetic scene's camera is for each frame (private): the static,
// orbit and sweep poses of SyntheticTrajectory, each a function of the frame
// index alone so frames can be rendered in any order.
//
//   detail::Trajectory path(options, camera, markerToWorld);
//   const cv::Matx44d worldToCamera = path.pose(17);
#pragma once

#include "SceneCamera.hpp"

#include <cstdint>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

namespace te::detail {

class Trajectory {
public:
    /// `camera` and `markerToWorld` belong to the scene and outlive this.
    Trajectory(const SyntheticOptions& o, const SceneCamera& camera,
               const std::vector<cv::Matx44d>& markerToWorld);

    /// World -> camera pose of frame `index`.
    cv::Matx44d pose(std::int64_t index) const;

private:
    /// A random view of marker index % count, fully inside the image.
    cv::Matx44d sweepPose(std::int64_t index) const;

    SyntheticTrajectory m_t;
    std::uint64_t m_seed;
    double m_markerSize;
    const SceneCamera& m_camera;
    const std::vector<cv::Matx44d>& m_markerToWorld;
};

} // namespace te::detail
