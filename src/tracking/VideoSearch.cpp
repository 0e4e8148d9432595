// MarkerTracker's search for markers: the whole frame, or on the video fast
// path (tracker.video) only regions around the markers of the previous
// frame (extended along their last motion) and around markers lost in the
// last fullSearchInterval frames, merged so no marker is found twice, with
// a full search at once when a marker of the previous frame is not found
// again. bench_tracking_moving measures it against a full search.
#include "MarkerTracker.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace te {

bool MarkerTracker::detect(const cv::Mat& gray, bool full) {
    m_detections.clear();
    if (full) {
        m_detector->detect(gray, 0.0, {0, 0}, m_detections);
        return true;
    }
    const cv::Rect image(0, 0, gray.cols, gray.rows);
    m_rois.clear();
    m_points.clear();
    for (const Track& t : m_tracks) {
        // Frames since the track was seen: 1 for the previous frame's
        // markers; up to fullSearchInterval for one lost since (blurred,
        // covered for a moment): searched near where it went, so it comes
        // back before the next full search.
        const std::int64_t age = m_frameCount - t.lastSeen;
        if (age < 1 || age > std::max(1, m_options.video.fullSearchInterval))
            continue;
        float minEdge = 1e9f, maxEdge = 0;
        for (int k = 0; k < 4; ++k) {
            const float e = static_cast<float>(cv::norm(t.corners[k] - t.corners[(k + 1) % 4]));
            minEdge = std::min(minEdge, e);
            maxEdge = std::max(maxEdge, e);
        }
        // Where it was and where it would be at the speed and growth of
        // its last two sightings: fast motion stays inside the region
        // without a wider margin for every marker.
        m_points.assign(t.corners.begin(), t.corners.end());
        if (t.prevSeen == t.lastSeen - 1) {
            const float a = static_cast<float>(age);
            for (std::size_t k = 0; k < 4; ++k)
                m_points.push_back(t.corners[k] + a * (t.corners[k] - t.prevCorners[k]));
        }
        const cv::Rect2f box = cv::boundingRect(m_points);
        const float m = static_cast<float>(m_options.video.roiMargin) * maxEdge *
                            std::min(2.0f, 0.5f + 0.5f * static_cast<float>(age)) +
                        4.0f;
        cv::Rect r(cvFloor(box.x - m), cvFloor(box.y - m), cvCeil(box.width + 2 * m),
                   cvCeil(box.height + 2 * m));
        r &= image;
        if (r.area() <= 0)
            continue;
        m_rois.push_back({r, m_options.video.minSizeFraction * minEdge});
    }
    // Merge overlapping regions so that no marker is found twice.
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < m_rois.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < m_rois.size() && !merged; ++j)
                if ((m_rois[i].rect & m_rois[j].rect).area() > 0) {
                    m_rois[i].rect |= m_rois[j].rect;
                    m_rois[i].minSide = std::min(m_rois[i].minSide, m_rois[j].minSide);
                    m_rois.erase(m_rois.begin() + static_cast<std::ptrdiff_t>(j));
                    merged = true;
                }
    }
    for (const Roi& r : m_rois)
        m_detector->detect(gray(r.rect), r.minSide, cv::Point2f(r.rect.tl()), m_detections);
    // A marker of the previous frame not found near where it was (it moved
    // fast, grew, or was covered): search the whole frame now rather than
    // lose it for a frame. The same for one lost in the last
    // fullSearchInterval frames: its region is searched at the region's
    // scale and grid, which on a blurred marker reads other frames than the
    // whole frame's search, so the periodic full searches alone could all
    // fall on frames where it cannot be read (bench_tracking_moving --seed
    // 500: a 29-frame run). Searching whole until it is back or the
    // interval has passed finds it in the first frame a full search can.
    for (const Track& t : m_tracks) {
        const std::int64_t age = m_frameCount - t.lastSeen;
        if (age < 1 || age > std::max(1, m_options.video.fullSearchInterval))
            continue;
        bool found = false;
        for (const Detection& d : m_detections)
            found = found || d.id == t.id;
        if (!found) {
            m_detections.clear();
            m_detector->detect(gray, 0.0, {0, 0}, m_detections);
            m_sinceFull = 0;
            return true;
        }
    }
    return false;
}

} // namespace te
