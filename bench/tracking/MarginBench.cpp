// Decision margins of true markers against false ids (issue 12): the data
// behind the defaults of tracker.aruco.mindecisionmargin (the aruco
// backend's code margin, src/tracking/CodeMargin.hpp: 0..1) and
// tracker.apriltag.mindecisionmargin (AprilTag's decision margin, grey
// levels). Every detector runs with the threshold off (0), and prints per
// dictionary or family:
// - true: markers found on the real photos of ../shared/data/photos (their
//   known ids), on the pixel-phase sweep (bench/tracking/PhaseSweep.hpp:
//   sides 48-196 px, 0-85 degrees, 8 sub-module offsets; clean, blur s1,
//   noise s4, JPEG 75; spaced and on paper with a narrow quiet zone) and on
//   the synthetic scene at steep views (10-75 degrees, 40-400 px, lens
//   distortion);
// - false: every detection on the marker-free images
//   (bench/tracking/MarkerFree.hpp), with the default error correction and
//   raised (errorcorrectionrate 1, maxhamming 2), and ids on the sweep that
//   are not there;
// then how many of each the default threshold keeps (the goal: every true
// marker, no false id).
//
//   bench_tracking_margin [--quick] [--data ../shared/data] [--worst N]
//                         [--size 640x480] [--dict DICT_7X7_1000]
//
// --size: the phase sweep's image size, its sides scaled with the larger
// side (the photos, the scene and the marker-free images do not change);
// --dict: that aruco dictionary only (the AprilTag families left out).
#include "MarkerFree.hpp"
#include "PhaseSweep.hpp"

#include <algorithm>
#include <bench/TrackingCommon.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <opencv2/core/utility.hpp>
#include <set>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace {

using namespace te;

std::optional<std::filesystem::path> dataDir(int argc, char** argv) {
    std::string d = bench::stringOption(argc, argv, "--data", "");
    if (d.empty())
        if (const char* env = std::getenv("THIRDEYE_SHARED_DATA"))
            d = env;
    if (d.empty())
        d = THIRDEYE_SHARED_DATA_DIR;
    if (std::filesystem::is_directory(d))
        return std::filesystem::path(d);
    return std::nullopt;
}

std::size_t gWorst = 2; // --worst N: least certain true markers listed per set

struct Sample {
    float margin;
    std::string where;
    int hamming = 0; // bits corrected (the aruco backend's threshold depends on it)
};

struct Population {
    std::vector<Sample> truth, falseDefault, falseRaised;
    // The right id near the right place, but corners more than a quarter
    // cell (at least 1.5 px) off: e.g. the outline of the paper read as the
    // marker. Neither kept nor counted against the threshold.
    std::vector<Sample> misplaced;
    // The default detector's own output on the phase sweep: right id and
    // corners, corners more than the tolerance off, ids not there.
    int defaultFound = 0, defaultMisplaced = 0, defaultWrong = 0;
};

// Largest corner distance between a detection and the truth.
double cornerError(const std::array<cv::Point2f, 4>& a, const std::array<cv::Point2f, 4>& b) {
    double e = 0;
    for (std::size_t k = 0; k < 4; ++k)
        e = std::max(e, static_cast<double>(cv::norm(a[k] - b[k])));
    return e;
}

double cornerTolerance(const std::string& dict, double side) {
    return std::max(1.5, 0.25 * side / (arucoDictionary(dict)->markerSize + 2));
}

// What one detector with these overrides (plus the threshold off) finds.
// `thresholdOff`: with the margin threshold at 0 (else the default's).
std::vector<Detection> detect(const std::string& backend, std::vector<std::string> o,
                              const cv::Mat& img, bool thresholdOff = true) {
    if (thresholdOff)
        o.push_back("tracker." + backend + ".mindecisionmargin=0");
    if (backend == "apriltag") {
        // AprilTag 3 itself: its margin (grey levels) is what
        // tracker.apriltag.mindecisionmargin filters; the fast detector's is
        // the aruco one, measured above with the DICT_APRILTAG_* sets.
        o.push_back("tracker.backend=apriltag");
        o.push_back("tracker.apriltag.detector=apriltag3");
    }
    static std::map<std::string, std::unique_ptr<MarkerDetector>> cache;
    std::string key = backend;
    for (const auto& s : o)
        key += "|" + s;
    auto& det = cache[key];
    if (!det)
        det = findDetectorBackend(backend).create(optionsFrom<TrackerOptions>(o));
    std::vector<Detection> out;
    det->detect(img, 0, {0, 0}, out);
    return out;
}

// The phase sweep of `dict`, read by `backend` with `o`.
// `size`: the sweep's image size, the sides scaled with its larger side (as
// bench_tracking_phase --size does).
void sweepTrue(const std::string& dict, const std::string& backend,
               const std::vector<std::string>& o, bool quick, cv::Size size, Population& p) {
    std::vector<double> sides =
        quick ? std::vector<double>{48, 102} : std::vector<double>{48, 56, 72, 102, 196};
    for (double& s : sides)
        s = std::round(s * std::max(size.width, size.height) / 1920.0);
    std::vector<double> angles;
    for (int a = 0; a < 90; a += quick ? 30 : 5)
        angles.push_back(a);
    std::vector<cv::Point2d> offsets;
    for (int i = 0; i < 8; ++i)
        offsets.emplace_back(i / 8.0, ((i * 3) % 8) / 8.0);
    for (auto arr : {sweep::Arrangement::Spaced, sweep::Arrangement::NarrowZone})
        for (auto cond : {sweep::Condition::Clean, sweep::Condition::Blur1,
                          sweep::Condition::Noise4, sweep::Condition::Jpeg75})
            for (double side : sides) {
                sweep::Layout l{dict, side, arr, size};
                unsigned seed = 1;
                for (const auto& batch : sweep::placements(l, offsets, angles)) {
                    const cv::Mat img = sweep::render(l, batch, cond, seed++);
                    // What the default itself keeps: its second try and
                    // its guards are not in the count by threshold below.
                    for (const auto& d : detect(backend, o, img, false)) {
                        const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
                        if (m < 0)
                            ++p.defaultWrong;
                        else if (cornerError(d.corners,
                                             batch[static_cast<std::size_t>(m)].corners) >
                                 cornerTolerance(dict, side))
                            ++p.defaultMisplaced;
                        else
                            ++p.defaultFound;
                    }
                    for (const auto& d : detect(backend, o, img)) {
                        const std::string where = std::string("sweep ") + sweep::name(arr) + " " +
                                                  sweep::name(cond) + " " +
                                                  std::to_string(static_cast<int>(side)) + " px";
                        const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
                        if (m >= 0)
                            (cornerError(d.corners, batch[static_cast<std::size_t>(m)].corners) <=
                                     cornerTolerance(dict, side)
                                 ? p.truth
                                 : p.misplaced)
                                .push_back({d.decisionMargin, where, d.hamming});
                        else
                            p.falseDefault.push_back({d.decisionMargin, where, d.hamming});
                    }
                }
            }
}

// The synthetic scene at steep views, one marker of `dict` per frame.
void sceneTrue(const std::string& dict, const std::string& backend,
               const std::vector<std::string>& o, int frames, Population& p) {
    SyntheticOptions so;
    so.size = {960, 540};
    so.pixelFormat = PixelFormat::GRAY;
    so.dictionary = dict;
    so.ids = {3, 7};
    so.seed = 5;
    so.trajectory.mode = SyntheticTrajectory::Mode::Sweep;
    so.trajectory.angleMin = 10;
    so.trajectory.angleMax = 75;
    so.trajectory.widthMin = 40;
    so.trajectory.widthMax = 400;
    so.distortion = {0.08, -0.12, 0.0005, -0.0003, 0.0};
    SyntheticScene scene(so);
    Frame f;
    for (int i = 0; i < frames; ++i) {
        scene.render(i, f);
        for (const auto& d : detect(backend, o, f.pixels)) {
            const MarkerTruth* t = nullptr;
            for (const auto& m : f.truth->markers)
                t = m.id == d.id ? &m : t;
            const Sample s{d.decisionMargin, "synthetic scene, frame " + std::to_string(i),
                           d.hamming};
            if (!t)
                p.falseDefault.push_back(s);
            else if (cornerError(d.corners, t->corners) <=
                     cornerTolerance(dict,
                                     cv::norm(t->corners[0] - t->corners[2]) / std::sqrt(2.0)))
                p.truth.push_back(s);
            else
                p.misplaced.push_back(s);
        }
    }
}

void falseOn(const std::vector<std::pair<std::string, cv::Mat>>& imgs, const std::string& backend,
             const std::vector<std::string>& o, std::vector<Sample>& out) {
    for (const auto& [name, img] : imgs)
        for (const auto& d : detect(backend, o, img))
            out.push_back({d.decisionMargin, name + ", id " + std::to_string(d.id), d.hamming});
}

float quantile(std::vector<Sample> v, double q) {
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.margin < b.margin; });
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)].margin;
}

std::string fmt(float v) {
    if (std::isnan(v))
        return "   none";
    char b[32];
    std::snprintf(b, sizeof b, "%7.3f", static_cast<double>(v));
    return b;
}

// `threshold`: the default's smallest margin kept, by bits corrected.
void print(const std::string& set, const Population& p,
           const std::function<double(int)>& threshold) {
    auto below = [&](const std::vector<Sample>& v) {
        int n = 0;
        for (const auto& s : v)
            n += s.margin < threshold(s.hamming) ? 1 : 0;
        return n;
    };
    // The aruco backend's rare codes (no bit corrected here) need less.
    char rareText[64] = "";
    if (threshold(0) != threshold(1000))
        std::snprintf(rareText, sizeof rareText, "; %.3g with no bit corrected", threshold(0));
    const std::string rare = rareText;
    std::printf("%-22s true %5zu: min %s p1 %s p5 %s median %s | false %3zu: max %s | raised "
                "%3zu: max %s | default %.3g: true lost %d, false kept %d, raised kept %d; "
                "misplaced %zu (kept %d)%s\n",
                set.c_str(), p.truth.size(), fmt(quantile(p.truth, 0)).c_str(),
                fmt(quantile(p.truth, 0.01)).c_str(), fmt(quantile(p.truth, 0.05)).c_str(),
                fmt(quantile(p.truth, 0.5)).c_str(), p.falseDefault.size(),
                fmt(quantile(p.falseDefault, 1)).c_str(), p.falseRaised.size(),
                fmt(quantile(p.falseRaised, 1)).c_str(), threshold(1000), below(p.truth),
                static_cast<int>(p.falseDefault.size()) - below(p.falseDefault),
                static_cast<int>(p.falseRaised.size()) - below(p.falseRaised), p.misplaced.size(),
                static_cast<int>(p.misplaced.size()) - below(p.misplaced), rare.c_str());
    std::printf("    the default itself on the sweep: %d found, %d with corners off, %d false\n",
                p.defaultFound, p.defaultMisplaced, p.defaultWrong);
    // The least certain true markers and the surest false ids, where they are.
    std::vector<Sample> t = p.truth, f = p.falseDefault;
    f.insert(f.end(), p.falseRaised.begin(), p.falseRaised.end());
    std::sort(t.begin(), t.end(), [](auto& a, auto& b) { return a.margin < b.margin; });
    std::sort(f.begin(), f.end(), [](auto& a, auto& b) { return a.margin > b.margin; });
    for (std::size_t i = 0; i < std::min<std::size_t>(gWorst, t.size()); ++i)
        std::printf("    least certain true: %.3f, %d bits corrected (%s)\n", t[i].margin,
                    t[i].hamming, t[i].where.c_str());
    for (std::size_t i = 0; i < std::min<std::size_t>(3, f.size()); ++i)
        std::printf("    surest false:       %.3f, %d bits corrected (%s)\n", f[i].margin,
                    f[i].hamming, f[i].where.c_str());
}

// The aruco backend's threshold depends on the bits corrected
// (arucoRequiredMargin: a rare code needs less); AprilTag's does not.
std::function<double(int)> defaultThreshold(const std::string& backend, const std::string& set) {
    const auto o = backend == "aruco"
                       ? optionsFrom<TrackerOptions>({"tracker.aruco.dictionary=" + set})
                       : optionsFrom<TrackerOptions>({"tracker.apriltag.family=" + set});
    if (backend == "aruco")
        return [a = o.aruco](int hamming) { return arucoRequiredMargin(a, hamming); };
    const double t = aprilTagMinDecisionMargin(o.apriltag);
    return [t](int) { return t; };
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    gWorst = static_cast<std::size_t>(std::stoi(bench::stringOption(argc, argv, "--worst", "2")));
    cv::setNumThreads(1);
    cv::Size size;
    try {
        size = bench::parseSize(bench::stringOption(argc, argv, "--size", "1920x1080"));
    } catch (const Error& e) {
        std::fprintf(stderr, "bench_tracking_margin: %s\n", e.what());
        return 2;
    }
    const std::string only = bench::stringOption(argc, argv, "--dict", "");
    const auto data = dataDir(argc, argv);
    const auto free = markerfree::images(data);
    std::printf("decision margins, threshold off; %zu marker-free images%s; phase sweep %dx%d\n",
                free.size(), data ? "" : " (no ../shared/data: photos left out)", size.width,
                size.height);

    std::printf("\naruco backend: code margin (fraction of half the contrast)\n");
    std::vector<std::string> dicts = arucoDictionaryNames();
    if (!only.empty())
        dicts = {only};
    else if (quick)
        dicts = {"DICT_4X4_50", "DICT_6X6_250"};
    for (const auto& dict : dicts) {
        Population p;
        const std::vector<std::string> o = {"tracker.aruco.dictionary=" + dict};
        falseOn(free, "aruco", o, p.falseDefault);
        auto raised = o;
        raised.push_back("tracker.aruco.errorcorrectionrate=1");
        falseOn(free, "aruco", raised, p.falseRaised);
        if (dict == "DICT_6X6_250" && data) {
            // The real photos: their markers are DICT_6X6_250.
            const std::map<std::string, std::set<int>> photos = {
                {"singlemarkersoriginal.jpg", {23, 40, 62, 98, 124, 203}},
                {"choriginal.jpg", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}},
                {"chocclusion_original.jpg", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 15}}};
            for (const auto& [file, ids] : photos) {
                const cv::Mat g =
                    cv::imread((*data / "photos" / file).string(), cv::IMREAD_GRAYSCALE);
                for (const char* fast : {"true", "false"}) {
                    auto of = o;
                    of.push_back(std::string("tracker.aruco.fast=") + fast);
                    for (const auto& d : detect("aruco", of, g))
                        (ids.count(d.id) ? p.truth : p.falseDefault)
                            .push_back({d.decisionMargin, file + ", id " + std::to_string(d.id),
                                        d.hamming});
                }
            }
        }
        sweepTrue(dict, "aruco", o, quick, size, p);
        sceneTrue(dict, "aruco", o, quick ? 8 : 40, p);
        print(dict, p, defaultThreshold("aruco", dict));
    }
    if (!only.empty())
        return 0;

    std::printf("\napriltag backend: AprilTag's decision margin (grey levels)\n");
    std::vector<std::string> fams = aprilTagFamilyNames();
    if (quick)
        fams = {"tag16h5", "tag36h11"};
    for (const auto& fam : fams) {
        Population p;
        const std::vector<std::string> o = {"tracker.apriltag.family=" + fam};
        falseOn(free, "apriltag", o, p.falseDefault);
        auto raised = o;
        raised.push_back("tracker.apriltag.maxhamming=2");
        falseOn(free, "apriltag", raised, p.falseRaised);
        const std::string dict = MarkerFamily::byName(fam).openCvDictionary();
        if (!dict.empty()) {
            sweepTrue(dict, "apriltag", o, quick, size, p);
            sceneTrue(dict, "apriltag", o, quick ? 8 : 40, p);
        }
        print(fam, p, defaultThreshold("apriltag", fam));
    }
    return 0;
}
