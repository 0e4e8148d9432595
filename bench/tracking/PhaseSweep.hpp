// The pixel-phase sweep (issue 12): markers drawn with cv::aruco::drawMarker
// at known sub-pixel positions, sides and rotations into 1920x1080 images,
// many per image, then degraded (blur, noise, JPEG). Where a marker falls on
// the pixel grid must not decide whether it is found. Shared by
// bench/tracking/PhaseSweepBench.cpp (the full sweep) and
// tests/unit/tracking/PhaseSweepTest.cpp (a sampled subset).
//
//   te::sweep::Layout l{.dictionary = "DICT_4X4_50", .side = 102};
//   for (auto& m : te::sweep::placements(l, offsets, angles)) ...
//   cv::Mat img = te::sweep::render(l, batch, te::sweep::Condition::Clean);
#pragma once

#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thirdeye/markers/Dictionary.hpp>
#include <vector>

namespace te::sweep {

enum class Condition { Clean, Blur1, Noise4, Jpeg75 };

/// Gaussian noise of `sigma` grey levels from `seed`, saturated to 8 bits
/// (the sweeps' noise condition; MovingSweep.hpp uses it too).
inline void addNoise(cv::Mat& img, double sigma, unsigned seed) {
    cv::Mat n(img.size(), CV_16SC1);
    cv::RNG rng(seed);
    rng.fill(n, cv::RNG::NORMAL, 0, sigma);
    cv::Mat f;
    img.convertTo(f, CV_16SC1);
    f += n;
    f.convertTo(img, CV_8UC1);
}

/// `img` encoded as JPEG at `quality` and decoded again (grey).
inline cv::Mat jpegRoundTrip(const cv::Mat& img, int quality) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, quality});
    return cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
}
inline const char* name(Condition c) {
    switch (c) {
    case Condition::Clean:
        return "clean";
    case Condition::Blur1:
        return "blur s1";
    case Condition::Noise4:
        return "noise s4";
    case Condition::Jpeg75:
        return "jpeg 75";
    }
    return "?";
}

/// How markers are laid out.
enum class Arrangement {
    Spaced,    // on grey 205, a side apart (no white margin: the grey is the quiet zone)
    Adjacent,  // a sixth of a side apart
    Border,    // touching the image border
    NarrowZone // white paper with a margin of 1/8 of the side on a darker grey (90)
};
inline const char* name(Arrangement a) {
    switch (a) {
    case Arrangement::Spaced:
        return "spaced";
    case Arrangement::Adjacent:
        return "adjacent";
    case Arrangement::Border:
        return "at the border";
    case Arrangement::NarrowZone:
        return "narrow quiet zone";
    }
    return "?";
}

struct Placed {
    int id = 0;
    cv::Point2d centre;
    double angle = 0;                   // degrees
    std::array<cv::Point2f, 4> corners; // OpenCV order (TL, TR, BR, BL as drawn)
};

struct Layout {
    std::string dictionary = "DICT_4X4_50";
    double side = 100; // px, the black square
    Arrangement arrangement = Arrangement::Spaced;
    cv::Size image{1920, 1080};
};

/// Markers (dx, dy) = offsets[i] (fractions of a module) and angles[j]
/// (degrees): every offset pair at every angle, placed on a grid of the
/// arrangement, as many images as needed. Ids cycle through the dictionary.
inline std::vector<std::vector<Placed>> placements(const Layout& l,
                                                   const std::vector<cv::Point2d>& offsets,
                                                   const std::vector<double>& angles) {
    const auto dict = arucoDictionary(l.dictionary);
    const int cells = dict->markerSize + 2;
    const double module = l.side / cells;
    // Diagonal of a turned marker plus the spacing.
    const double diag = l.side * std::sqrt(2.0);
    const double gap = l.arrangement == Arrangement::Adjacent     ? l.side / 6
                       : l.arrangement == Arrangement::NarrowZone ? l.side * 0.6
                                                                  : l.side * 0.5;
    const double pitch = (l.arrangement == Arrangement::Adjacent ? l.side : diag) + gap;
    std::vector<cv::Point2d> slots;
    if (l.arrangement == Arrangement::Border) {
        // Along the four edges, the marker's bounding box 1 px from the edge.
        const double h = diag / 2 + 1;
        for (double x = h; x + h <= l.image.width; x += pitch) {
            slots.emplace_back(x, h);
            slots.emplace_back(x, l.image.height - h);
        }
        for (double y = h + pitch; y + h + pitch <= l.image.height; y += pitch) {
            slots.emplace_back(h, y);
            slots.emplace_back(l.image.width - h, y);
        }
    } else {
        const double m = diag / 2 + 4;
        for (double y = m; y + m <= l.image.height; y += pitch)
            for (double x = m; x + m <= l.image.width; x += pitch)
                slots.emplace_back(x, y);
    }
    std::vector<std::vector<Placed>> images;
    if (slots.empty())
        return images;
    int id = 0;
    const int ids = dict->bytesList.rows;
    std::size_t slot = slots.size();
    for (double a : angles)
        for (const auto& o : offsets) {
            if (slot == slots.size()) {
                images.emplace_back();
                slot = 0;
            }
            Placed p;
            p.id = id++ % ids;
            // Whole pixels from the slot, then the sub-module offset.
            p.centre = cv::Point2d(std::floor(slots[slot].x) + o.x * module,
                                   std::floor(slots[slot].y) + o.y * module);
            p.angle = a;
            const double r = a * CV_PI / 180, c = std::cos(r), s = std::sin(r);
            const double hs = l.side / 2;
            const cv::Point2d local[4] = {{-hs, -hs}, {hs, -hs}, {hs, hs}, {-hs, hs}};
            for (int k = 0; k < 4; ++k)
                p.corners[static_cast<std::size_t>(k)] =
                    cv::Point2f(static_cast<float>(p.centre.x + c * local[k].x - s * local[k].y),
                                static_cast<float>(p.centre.y + s * local[k].x + c * local[k].y));
            images.back().push_back(p);
            ++slot;
        }
    return images;
}

/// Renders one image of `markers`. Pixel convention: OpenCV's (the centre
/// of the top-left pixel at 0, 0; corners are on pixel edges of the black
/// square). Each marker is drawn 4x supersampled and area-averaged.
inline cv::Mat render(const Layout& l, const std::vector<Placed>& markers, Condition cond,
                      unsigned seed = 1) {
    const bool narrow = l.arrangement == Arrangement::NarrowZone;
    cv::Mat img(l.image, CV_8UC1, cv::Scalar(narrow ? 90 : 205));
    const auto dict = arucoDictionary(l.dictionary);
    const int cells = dict->markerSize + 2, cellPx = 16;
    const int ss = 4;
    for (const auto& p : markers) {
        cv::Mat marker;
        cv::aruco::drawMarker(dict, p.id, cells * cellPx, marker, 1);
        // Narrow zone: white paper of 1/8 of the side around the marker.
        const int margin = narrow ? cells * cellPx / 8 : 0;
        cv::Mat tile(marker.rows + 2 * margin, marker.cols + 2 * margin, CV_8UC1, cv::Scalar(255));
        marker.copyTo(tile(cv::Rect(margin, margin, marker.cols, marker.rows)));
        const double scale = l.side / marker.cols; // image px per tile px
        const double ext = (tile.cols * scale) * std::sqrt(2.0) / 2 + 2;
        const cv::Rect box =
            cv::Rect(static_cast<int>(std::floor(p.centre.x - ext)),
                     static_cast<int>(std::floor(p.centre.y - ext)), static_cast<int>(2 * ext + 2),
                     static_cast<int>(2 * ext + 2)) &
            cv::Rect(0, 0, img.cols, img.rows);
        if (box.empty())
            continue;
        // Tile pixel u (edges [u, u + 1]) -> image pixel coordinates:
        // centre + R * scale * (u + 0.5 - tc), tc the tile's centre.
        const double r = p.angle * CV_PI / 180, c = std::cos(r), s = std::sin(r);
        const double d = 0.5 - tile.cols / 2.0;
        const cv::Matx23d A(c * scale, -s * scale, p.centre.x + scale * (c * d - s * d), s * scale,
                            c * scale, p.centre.y + scale * (s * d + c * d));
        // Into the supersampled ROI: x_s = (x - box.x + 0.5) * ss - 0.5.
        cv::Matx23d B(ss * A(0, 0), ss * A(0, 1), ss * (A(0, 2) - box.x + 0.5) - 0.5, ss * A(1, 0),
                      ss * A(1, 1), ss * (A(1, 2) - box.y + 0.5) - 0.5);
        cv::Mat big;
        cv::resize(img(box), big, cv::Size(), ss, ss, cv::INTER_NEAREST);
        cv::warpAffine(tile, big, cv::Mat(B), big.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
        cv::Mat small;
        cv::resize(big, small, box.size(), 0, 0, cv::INTER_AREA);
        small.copyTo(img(box));
    }
    switch (cond) {
    case Condition::Clean:
        break;
    case Condition::Blur1:
        cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
        break;
    case Condition::Noise4:
        addNoise(img, 4, seed);
        break;
    case Condition::Jpeg75:
        img = jpegRoundTrip(img, 75);
        break;
    }
    return img;
}

/// Index of the placed marker that detection (id, corners) is, or -1.
inline int matchPlaced(const std::vector<Placed>& markers, int id,
                       const std::array<cv::Point2f, 4>& corners, double side) {
    const cv::Point2f c = (corners[0] + corners[1] + corners[2] + corners[3]) * 0.25f;
    for (std::size_t i = 0; i < markers.size(); ++i)
        if (markers[i].id == id && cv::norm(cv::Point2d(c) - markers[i].centre) < side / 4)
            return static_cast<int>(i);
    return -1;
}

} // namespace te::sweep
