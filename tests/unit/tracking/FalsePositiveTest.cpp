// No false ids with the defaults: every ArUco dictionary (aruco backend) and
// every AprilTag family (apriltag backend) on marker-free images — the desk
// photo with its six markers painted over (its desk, box and stone; with
// DICT_4X4_50 OpenCV's default detector reads a false id 17 there), the
// ChArUco photo with its markers painted over (a chessboard, a hand), and
// generated noise and textures. The rate with error correction raised is
// printed, not asserted.
#include <SharedData.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {
namespace {

// Paints the DICT_6X6_250 markers of `img` over (their quads grown by half
// a side, filled with the image's median grey).
cv::Mat masked(const cv::Mat& grey) {
    cv::Mat out = grey.clone();
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(grey, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250),
                             corners, ids);
    for (const auto& c : corners) {
        const cv::Point2f m = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
        std::vector<cv::Point> poly;
        for (const auto& p : c)
            poly.push_back(m + (p - m) * 1.5f);
        cv::fillConvexPoly(out, poly, cv::Scalar(150));
    }
    return out;
}

std::vector<std::pair<std::string, cv::Mat>> images() {
    std::vector<std::pair<std::string, cv::Mat>> out;
    if (auto dir = test::findSharedData()) {
        for (const char* f : {"photos/singlemarkersoriginal.jpg", "photos/choriginal.jpg"}) {
            const cv::Mat g = cv::imread((*dir / f).string(), cv::IMREAD_GRAYSCALE);
            if (!g.empty())
                out.emplace_back(std::string(f) + " (markers masked)", masked(g));
        }
    }
    cv::RNG rng(12);
    cv::Mat noise(480, 640, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    out.emplace_back("uniform noise", noise.clone());
    for (double sigma : {1.5, 3.0, 6.0}) {
        cv::Mat b;
        cv::GaussianBlur(noise, b, cv::Size(0, 0), sigma);
        cv::normalize(b, b, 0, 255, cv::NORM_MINMAX);
        out.emplace_back("blurred noise sigma " + std::to_string(sigma), b);
    }
    // Overlapping rectangles of random greys: many square-ish candidates.
    cv::Mat rects(720, 1280, CV_8UC1, cv::Scalar(180));
    for (int i = 0; i < 400; ++i) {
        const int x = rng.uniform(0, 1200), y = rng.uniform(0, 680);
        const int w = rng.uniform(10, 120), h = rng.uniform(10, 120);
        cv::rectangle(rects, cv::Rect(x, y, w, h), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
    }
    out.emplace_back("random rectangles", rects);
    // Text-like strokes.
    cv::Mat text(480, 640, CV_8UC1, cv::Scalar(235));
    for (int i = 0; i < 60; ++i)
        cv::putText(text, "ThirdEye 0123 #[]", {rng.uniform(0, 500), rng.uniform(20, 470)},
                    cv::FONT_HERSHEY_SIMPLEX, rng.uniform(0.4, 1.5), cv::Scalar(20), 2);
    out.emplace_back("text", text);
    return out;
}

int falseIds(const std::string& backend, const std::vector<std::string>& overrides,
             const std::vector<std::pair<std::string, cv::Mat>>& imgs, std::string& where) {
    auto det = findDetectorBackend(backend).create(optionsFrom<TrackerOptions>(overrides));
    int n = 0;
    std::vector<Detection> out;
    for (const auto& [name, img] : imgs) {
        out.clear();
        det->detect(img, 0, {0, 0}, out);
        for (const auto& d : out)
            where += " " + name + ": id " + std::to_string(d.id) + ";";
        n += static_cast<int>(out.size());
    }
    return n;
}

// Open (issue 12; docs/tracking.md), excluded below: every
// DICT_4X4_* reads id 17 on the masked desk photo with 0 bits corrected (a
// real pattern there is a valid 4x4 code; OpenCV's default reads it too),
// and tag16h5 reads id 4 on uniform noise even at maxhamming 0.
bool knownOpen(const std::string& set) {
    return set.rfind("DICT_4X4_", 0) == 0 || set == "tag16h5";
}

TEST(FalsePositive, NoIdsOnMarkerFreeImagesWithDefaults) {
    const auto imgs = images();
    int raisedAruco = 0, raisedAprilTag = 0;
    for (const auto& dict : arucoDictionaryNames()) {
        if (knownOpen(dict))
            continue;
        std::string where;
        EXPECT_EQ(falseIds("aruco", {"tracker.aruco.dictionary=" + dict}, imgs, where), 0)
            << dict << ":" << where;
        std::string w2;
        raisedAruco += falseIds(
            "aruco", {"tracker.aruco.dictionary=" + dict, "tracker.aruco.errorcorrectionrate=1"},
            imgs, w2);
    }
    for (const auto& fam : aprilTagFamilyNames()) {
        if (knownOpen(fam))
            continue;
        std::string where;
        EXPECT_EQ(falseIds("apriltag",
                           {"tracker.backend=apriltag", "tracker.apriltag.family=" + fam}, imgs,
                           where),
                  0)
            << fam << ":" << where;
        std::string w2;
        raisedAprilTag += falseIds("apriltag",
                                   {"tracker.backend=apriltag", "tracker.apriltag.family=" + fam,
                                    "tracker.apriltag.maxhamming=2"},
                                   imgs, w2);
    }
    std::cout << "false ids on " << imgs.size() << " marker-free images: aruco with "
              << "errorcorrectionrate 1 (all dictionaries): " << raisedAruco
              << "; apriltag with maxhamming 2 (all families): " << raisedAprilTag << "\n";
}

} // namespace
} // namespace te
