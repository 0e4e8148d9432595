// CodeMargin: how surely an ArUco-style marker (black border of `border`
// cells around bits x bits data cells) reads as the code it was decoded
// as — the aruco backend's counterpart of AprilTag's decision margin. Every
// cell's mean grey (its central quarter, so blur across cell edges counts
// little) is compared with a model of the marker's black and white levels
// fitted to all cells (one shared linear illumination gradient, a black and
// a white offset): a cell's margin is its distance from the black/white
// threshold on its code's side, over half the black-white contrast (1: as
// dark or bright as the model says, 0: on the threshold, < 0: wrong side).
// The marker's margin is the least certain cell's, border cells included (a
// border must be uniformly dark); data cells on the wrong side are the bits
// error correction fixed: counted in `hamming`, left out of the minimum.
//
//   const te::CodeMargin q = te::arucoCodeMargin(gray, corners, *dict, id, 1);
//   if (q.margin < te::requiredMargin(options, *dict, q.hamming)) drop();
#pragma once

#include <array>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace te {

class Binder;
struct ArucoOptions;

struct CodeMargin {
    float margin = 0;        ///< least certain cell (data cells read right, and border), >= 0
    float dataMargin = 0;    ///< least certain data cell read right
    float borderMargin = 0;  ///< least certain border cell (< 0: one is on the wrong side)
    float vertexMargin = 0;  ///< least certain grid vertex inside four cells of one colour
    float contrast = 0;      ///< fitted white - black, grey levels
    float quietContrast = 0; ///< the quiet zone around the marker - black
    int hamming = 0;         ///< data cells on the wrong side (the bits corrected)
};

/// The margin of marker `id` of `dict` at `corners` (outer corners of the
/// black border, the marker's top-left first, clockwise; OpenCV pixel
/// convention) in `gray` (CV_8UC1); `alsoInverted`: or as a white-on-black
/// marker, whichever reads surer.
CodeMargin arucoCodeMargin(const cv::Mat& gray, const std::vector<cv::Point2f>& corners,
                           const cv::aruco::Dictionary& dict, int id, int border,
                           bool alsoInverted = false);

/// The chance that a random bit pattern (in any of its 4 rotations; either
/// polarity when `alsoInverted`) lies within `hamming` bits of one of
/// `dict`'s codes: how much a read with that many bits corrected says by
/// itself (4X4_50 at 0 bits: 3e-3; 6X6_250: 1.5e-8; 7X7_1000: 7e-12).
double chanceOfCode(const cv::aruco::Dictionary& dict, int hamming, bool alsoInverted);

/// The margin a read of `dict` with `hamming` bits corrected needs:
/// options.rareCodeMargin where its chance is below one in a million,
/// else options.minDecisionMargin (the lower of the two).
double requiredMargin(const ArucoOptions& options, const cv::aruco::Dictionary& dict, int hamming);

/// Declares tracker.aruco.mindecisionmargin and rarecodemargin in the aruco
/// group `ar`.
void describeArucoDecisionMargin(Binder& ar, ArucoOptions& options);

} // namespace te
