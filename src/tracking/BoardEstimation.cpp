// MarkerTracker's board pose (tracker.board): the board's markers among this
// frame's detections, ChArUco corners interpolated when the board has them
// (better located than marker corners), IPPE with the previous board pose
// choosing between ambiguous solutions, LM refinement, the reprojection
// error and the pose filter.
#include "MarkerTracker.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <thirdeye/tracking/Pose.hpp>

namespace te {

void MarkerTracker::estimateBoard(const cv::Mat& gray, double time) {
    BoardPose& bp = m_result.board;
    m_boardCorners.clear();
    m_boardIds.clear();
    for (const Detection& d : m_detections) {
        if (d.id < 0 || d.id >= static_cast<int>(m_isBoardId.size()) ||
            !m_isBoardId[static_cast<std::size_t>(d.id)])
            continue;
        m_boardCorners.emplace_back(d.corners.begin(), d.corners.end());
        m_boardIds.push_back(d.id);
    }
    bp.markersUsed = static_cast<int>(m_boardIds.size());
    if (m_boardIds.empty())
        return;

    // Object points in board coordinates (centred, y up, z out), so the
    // pose comes out in them directly.
    const cv::Matx44d& T = m_boardFromCv;
    auto toBoard = [&T](const cv::Point3f& p) {
        const cv::Vec4d q = T * cv::Vec4d(p.x, p.y, p.z, 1);
        return cv::Point3f(static_cast<float>(q[0]), static_cast<float>(q[1]),
                           static_cast<float>(q[2]));
    };
    m_obj.clear();
    m_img.clear();
    if (m_charuco) {
        // Chessboard corners are better located than marker corners; they
        // need at least two markers around them.
        try {
            cv::aruco::interpolateCornersCharuco(m_boardCorners, m_boardIds, gray, m_charuco,
                                                 m_charucoCorners, m_charucoIds, m_K, m_D, 2);
        } catch (const cv::Exception&) {
            m_charucoIds.release();
        }
        if (m_charucoIds.total() >= 4 &&
            !cv::aruco::testCharucoCornersCollinear(m_charuco, m_charucoIds)) {
            for (std::size_t i = 0; i < m_charucoIds.total(); ++i) {
                const int id = m_charucoIds.at<int>(static_cast<int>(i));
                m_obj.push_back(
                    toBoard(m_charuco->chessboardCorners[static_cast<std::size_t>(id)]));
                m_img.push_back(m_charucoCorners.at<cv::Point2f>(static_cast<int>(i)));
            }
            bp.fromCharucoCorners = true;
        }
    }
    if (m_obj.empty()) {
        cv::aruco::getBoardObjectAndImagePoints(m_board, m_boardCorners, m_boardIds, m_boardObj,
                                                m_boardImg);
        for (int i = 0; i < m_boardObj.rows * m_boardObj.cols; ++i) {
            m_obj.push_back(toBoard(m_boardObj.at<cv::Point3f>(i)));
            m_img.push_back(m_boardImg.at<cv::Point2f>(i));
        }
    }
    if (m_obj.size() < 4)
        return;
    bp.pointsUsed = static_cast<int>(m_obj.size());

    std::array<PoseSolution, 2> sol;
    const int n = solvePlanar(cv::SOLVEPNP_IPPE, sol);
    if (n == 0)
        return;
    const bool recent =
        m_boardSeenBefore && m_frameCount - m_boardLastSeen <= m_options.filter.resetAfter + 1;
    const int c = choose(sol, n, isAmbiguous(sol, n), recent ? &m_boardRvec : nullptr);
    cv::Vec3d rvec = sol[static_cast<std::size_t>(c)].rvec;
    cv::Vec3d tvec = sol[static_cast<std::size_t>(c)].tvec;
    try {
        cv::solvePnPRefineLM(m_obj, m_img, m_K, m_D, rvec, tvec);
    } catch (const cv::Exception&) {
        // keep the IPPE solution
    }
    cv::projectPoints(m_obj, rvec, tvec, m_K, m_D, m_projected);
    double sum = 0;
    for (std::size_t k = 0; k < m_img.size(); ++k) {
        const cv::Point2f e = m_projected[k] - m_img[k];
        sum += e.dot(e);
    }
    bp.reprojectionError = std::sqrt(sum / static_cast<double>(m_img.size()));
    m_boardRvec = rvec;
    m_boardTvec = tvec;
    m_boardSeenBefore = true;
    if (m_options.filter.enabled) {
        if (!recent)
            m_boardFilter.reset();
        m_boardFilter.apply(time, rvec, tvec);
        bp.filtered = true;
    }
    m_boardLastSeen = m_frameCount;
    bp.found = true;
    bp.rvec = rvec;
    bp.tvec = tvec;
    bp.modelMatrix = modelMatrixFromPose(rvec, tvec);
}

} // namespace te
