// CoverageReport: which parts of the image the accepted calibration corners
// cover — as a number (the fraction of a grid of cells, 12x9 by default,
// holding at least one corner), as advice naming the regions of a 3x3 split
// of the image (top-left ... bottom-right) where the board should be held
// next, and as a picture (cells shaded by how many corners fell in them,
// every corner dotted, each view's outline drawn).
//
// Distortion is strongest near the image border, so a calibration whose
// corners all sit in the middle can fit those views well and still be wrong
// at the edges: the advice is what makes the next session better.
//
//   te::CoverageReport cov(imageSize);
//   cov.addView(corners);
//   te::logInfo(cov.summary() + "; " + cov.advice());
//   cv::imwrite("coverage.png", cov.render());
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace te {

/// Where the corners of the accepted views fall (see the top of this file).
class CoverageReport {
public:
    /// An empty report for images of `imageSize`, measured on `grid` cells.
    explicit CoverageReport(cv::Size imageSize = {}, cv::Size grid = {12, 9});

    /// Adds one view's corners (pixels; points outside the image are ignored).
    void addView(const std::vector<cv::Point2f>& corners);

    cv::Size imageSize() const { return m_imageSize; } ///< as constructed
    cv::Size grid() const { return m_grid; }           ///< cells, columns x rows
    /// Views added.
    int views() const { return static_cast<int>(m_views.size()); }
    /// Corners per cell (grid.height x grid.width).
    const cv::Mat1i& counts() const { return m_counts; }
    int cellsHit() const; ///< cells holding at least one corner
    /// cellsHit() / cell count, 0..1.
    double fraction() const;
    /// Regions (of a 3x3 split) with no corner at all, and with corners in
    /// fewer than half their cells, named "top-left", "top", ..., "centre".
    std::vector<std::string> emptyRegions() const;  ///< regions without a corner
    std::vector<std::string> sparseRegions() const; ///< regions with corners in < half their cells
    /// "corners cover 43 % of the image (47 of 108 cells of a 12x9 grid)".
    std::string summary() const;
    /// "no corners in the top-left and bottom-right — hold the board there
    /// next", or that the coverage is good.
    std::string advice() const;
    /// The picture (BGR, imageSize) with the summary written on it.
    cv::Mat render() const;

private:
    int cellOf(cv::Point2f p) const; ///< index or -1
    cv::Size m_imageSize;
    cv::Size m_grid;
    cv::Mat1i m_counts;
    std::vector<std::vector<cv::Point2f>> m_views;
};

} // namespace te
