// Draws the synthetic scene's printed markers over the rendered table
// (private). Each marker is kept as a pyramid of exact bitmaps (paper, ink
// and quiet zone, 2^k texels per cell, built on first use); a marker is
// resampled at supersample^2 samples per pixel over its own image region,
// box-filtered down and laid over the image, so its edges are anti-aliased
// and sit where the geometry puts them.
//
//   detail::MarkerRasteriser markers(options, camera);
//   markers.render(0, worldToCamera * markerToWorld[0], bgr);
#pragma once

#include "SceneCamera.hpp"

#include <opencv2/aruco.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

namespace te::detail {

class MarkerRasteriser {
public:
    /// Markers o.ids of o.dictionary (te::Error naming input.synthetic.ids
    /// for an id not in it). `camera` belongs to the scene and outlives this.
    MarkerRasteriser(const SyntheticOptions& o, const SceneCamera& camera);

    /// Lays marker i (its index in o.ids), seen at `markerToCamera`, over
    /// `bgr` (CV_8UC3, the camera's image size).
    void render(int i, const cv::Matx44d& markerToCamera, cv::Mat& bgr);

private:
    struct Art {
        int id = 0;
        std::vector<cv::Mat> levels; // [k]: 2^k texels per cell, built on first use
    };

    /// Marker i's bitmap at 2^k texels per cell: CV_8UC2 (grey, alpha).
    const cv::Mat& level(int i, int k);
    /// The general path: a map of every supersample's texel, then remap.
    void remap(cv::Matx33d T, const cv::Mat& tex, int rx0, int ry0, int rw, int rh, cv::Mat& super);
    /// Box-filters the supersampled sheet to pixels and lays it over `bgr`.
    void composite(const cv::Mat& super, int rx0, int ry0, int rw, int rh, cv::Mat& bgr);

    const SceneCamera& m_camera;
    double m_markerSize, m_quietZone;
    int m_supersample;
    cv::Ptr<cv::aruco::Dictionary> m_dict;
    int m_cells = 0; // cells across a marker, border included
    std::vector<Art> m_art;
    std::vector<unsigned char> m_mapBuf, m_superBuf, m_areaBuf; // per-frame scratch
};

} // namespace te::detail
