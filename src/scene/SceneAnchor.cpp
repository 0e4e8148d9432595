#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/calib3d.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/scene/SceneAnchor.hpp>
#include <thirdeye/scene/SceneOptions.hpp>

namespace te {

void SceneAnchor::configure(const ParameterList& c, const CameraModel& camera, cv::Size frame) {
    const auto o = readOptions<SceneOptions>(c);
    m_anchorId = o.anchor;
    m_every = o.everyMarker;
    const std::string& mode = o.poseMode;
    m_board = boardDefinition(c, "tracker.board");
    if (mode == "tracked")
        return;
    cv::Vec3d rvec, tvec;
    if (mode == "fixed") {
        const auto& r = o.rvec;
        const auto& t = o.tvec;
        if (r.size() != 3 || t.size() != 3)
            throw Error("scene.pose.rvec and scene.pose.tvec: need 3 values each");
        rvec = {r[0], r[1], r[2]};
        tvec = {t[0], t[1], t[2]};
    } else {
        const auto& k = o.corners;
        const auto& sz = o.poseSize;
        if (k.size() != 8)
            throw Error("scene.pose.corners: needs 8 values (x, y of 4 corners), got " +
                        std::to_string(k.size()));
        if (sz.size() != 2 || sz[0] <= 0 || sz[1] <= 0)
            throw Error("scene.pose.size: needs 2 positive values (width, height in m)");
        const double w = sz[0] / 2, h = sz[1] / 2;
        const std::vector<cv::Point3d> object{{-w, h, 0}, {w, h, 0}, {w, -h, 0}, {-w, -h, 0}};
        std::vector<cv::Point2d> image;
        for (int i = 0; i < 4; ++i)
            image.emplace_back(k[2 * i], k[2 * i + 1]);
        const CameraModel cam = camera.scaledTo(frame);
        const cv::Mat K(cam.intrinsics().K);
        if (!cv::solvePnP(object, image, K, cam.intrinsics().distortion, rvec, tvec, false,
                          cv::SOLVEPNP_IPPE))
            throw Error("scene.pose.corners: no pose fits these corners");
    }
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    glm::mat4 m(1.0f);
    for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col)
            m[col][r] = static_cast<float>(R(r, col));
        m[3][r] = static_cast<float>(tvec[r]);
    }
    // OpenCV camera -> OpenGL camera: flip y and z.
    const glm::mat4 flip = glm::scale(glm::mat4(1), glm::vec3(1, -1, -1));
    m_fixed = flip * m;
}

bool SceneAnchor::update(const std::vector<MarkerInfo>& markers, const BoardPose& board,
                         glm::mat4& view, std::vector<glm::mat4>& placements) const {
    placements.clear(); // keeps capacity
    if (m_fixed) {
        view = *m_fixed;
        placements.push_back(glm::mat4(1.0f));
        return true;
    }
    if (board.found) {
        view = board.modelMatrix;
        placements.push_back(glm::mat4(1.0f));
        return true;
    }
    const MarkerInfo* anchor = nullptr;
    for (const auto& m : markers)
        if (!anchor && (m_anchorId < 0 || m.id == m_anchorId))
            anchor = &m;
    if (!anchor)
        return false;
    view = anchor->modelMatrix;
    const glm::mat4 toWorld = glm::inverse(view);
    for (const auto& m : markers)
        if (&m == anchor || m_every)
            placements.push_back(&m == anchor ? glm::mat4(1.0f) : toWorld * m.modelMatrix);
    return true;
}

} // namespace te
