// SceneAnchor: the effects' world (world -> OpenGL camera) and where
// objects stand in it — the tracked board (tracker.board) or a marker
// (scene.anchor, objects on every marker with scene.everymarker), or a pose
// given in the configuration (scene.pose.mode = fixed) or solved from four
// image corners of a known rectangle (corners), for photos whose markers
// cannot be decoded (gboriginal.png).
//
//   te::SceneAnchor anchor;
//   anchor.configure(config, camera, frame.size);
//   if (anchor.update(markers, board, view, placements)) { ... draw at each placement ... }
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <optional>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>
#include <vector>

namespace te {

/// The effects' world (world -> OpenGL camera) and where objects stand in it.
class SceneAnchor {
public:
    /// Reads scene.anchor, scene.everymarker, scene.pose.* and tracker.board;
    /// solves the fixed or corners pose for the camera at the frame's size.
    void configure(const ParameterList& config, const CameraModel& camera, cv::Size frame);

    /// This frame's world -> camera and the placements (world) of objects;
    /// false when there is no anchor in view.
    bool update(const std::vector<MarkerInfo>& markers, const BoardPose& board, glm::mat4& view,
                std::vector<glm::mat4>& placements) const;
    /// The tracked board's extent (for shadow.catcher.fromboard), or none.
    std::optional<glm::vec2> boardExtent() const {
        if (m_board.type == BoardType::None)
            return std::nullopt;
        const cv::Size2d e = m_board.extent();
        return glm::vec2(static_cast<float>(e.width), static_cast<float>(e.height));
    }

private:
    int m_anchorId = -1;
    bool m_every = true;
    BoardDefinition m_board;
    std::optional<glm::mat4> m_fixed;
};

} // namespace te
