// The video fast path against a full search on the moving sweep (issue 12):
// rendered 1920x1080 videos (MovingSweep.hpp: drift, fast and jerky
// motion, spin, tilt, zoom, border crossings, sudden appearances, a marker
// joining tracked ones, three fast markers) in DICT_4X4_50 and
// DICT_6X6_250, clean, with motion blur, noise s4 and JPEG 75. Every frame
// goes to a full search (the ThirdEye default without tracker.video), to
// the video fast path with fullsearchinterval 10 (the default), 5 and 30,
// and to OpenCV's default detectMarkers. Per scenario and condition it
// prints the marker-frames a full search finds and the fast path misses,
// split into markers the fast path had in the previous frame ("tracked":
// they must be searched again at once) and markers it did not have (new or
// lost ones, found at the next full search: at most fullsearchinterval - 1
// frames late), the longest such run, wrong ids, and the CPU time per frame.
//
//   bench_tracking_moving [--quick] [--frames N] [--seed N] [--scenario I] [--condition I]
//
// --seed draws other paths, speeds and sizes (default 1); --scenario and
// --condition run one of each alone (indices from 0 in the order above).
// Everything runs on one thread.
#include "MovingSweep.hpp"

#include <bench/TrackingCommon.hpp>
#include <cstdio>
#include <ctime>
#include <opencv2/core/utility.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace {

using namespace te;

double cpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// One detector's figures over some videos.
struct Figures {
    int found = 0; // truth marker-frames found
    int wrong = 0; // detections matching no marker shown
    int fullSearches = 0;
    int frames = 0;
    double cpu = 0; // ms, summed
    // Against the full search (fast path) or nothing (others).
    int missTracked = 0, missUntracked = 0, longest = 0, longestMisses = 0;
    // What the fast path promises frame by frame (both must be 0): misses of
    // a marker it had in the last fullsearchinterval frames, and misses in a
    // frame it searched whole.
    int missRecent = 0, missInFull = 0;
    // Marker-frames OpenCV's default finds and this one misses.
    int cvOnly = 0;
    void add(const Figures& o) {
        found += o.found;
        wrong += o.wrong;
        fullSearches += o.fullSearches;
        frames += o.frames;
        cpu += o.cpu;
        missTracked += o.missTracked;
        missUntracked += o.missUntracked;
        longest = std::max(longest, o.longest);
        longestMisses = std::max(longestMisses, o.longestMisses);
        missRecent += o.missRecent;
        missInFull += o.missInFull;
        cvOnly += o.cvOnly;
    }
};

struct Row {
    int markers = 0; // truth marker-frames, fully visible
    std::vector<Figures> f;
    void add(const Row& o) {
        markers += o.markers;
        if (f.size() < o.f.size())
            f.resize(o.f.size());
        for (std::size_t i = 0; i < o.f.size(); ++i)
            f[i].add(o.f[i]);
    }
};

// Detector 0 is the full search, 1..3 the fast path, 4 OpenCV's default.
constexpr int kFull = 0, kCv = 4, kDetectors = 5;
const int kIntervals[3] = {10, 5, 30};
const char* const kNames[kDetectors] = {"full", "fast 10", "fast 5", "fast 30", "OpenCV"};

Row runVideo(const moving::Video& v, moving::Condition cond, unsigned seed) {
    moving::Renderer renderer(v.dictionary, v.image);
    std::vector<std::unique_ptr<Tracker>> trackers;
    trackers.push_back(moving::makeTracker(v.dictionary, 0));
    for (int iv : kIntervals)
        trackers.push_back(moving::makeTracker(v.dictionary, iv));
    const auto cvDict = cv::aruco::getPredefinedDictionary(arucoDictionaryId(v.dictionary));
    const auto cvParams = cv::aruco::DetectorParameters::create();
    Row row;
    row.f.resize(kDetectors);
    std::vector<moving::LossRuns> runs(3);
    // Whether each fast path found marker id in the previous frame.
    std::vector<std::map<int, bool>> had(3);
    std::vector<moving::PromiseCheck> promise;
    for (int iv : kIntervals)
        promise.emplace_back(iv);
    // Whether each detector searched the whole of this frame.
    std::vector<char> searchedWhole(kDetectors, 0);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    for (std::size_t fi = 0; fi < v.frames.size(); ++fi) {
        const auto& truth = v.frames[fi];
        Frame frame;
        frame.pixels = renderer.render(truth, cond, seed + static_cast<unsigned>(fi));
        frame.format = PixelFormat::GRAY;
        frame.size = v.image;
        frame.index = static_cast<std::int64_t>(fi);
        frame.mediaTime = static_cast<double>(fi) / 30.0;
        // found[d][m]: detector d found truth marker m.
        std::vector<std::vector<char>> found(kDetectors, std::vector<char>(truth.size(), 0));
        for (int d = 0; d < kDetectors; ++d) {
            Figures& fg = row.f[static_cast<std::size_t>(d)];
            std::vector<std::pair<int, std::array<cv::Point2f, 4>>> dets;
            const double t0 = cpuMs();
            if (d == kCv) {
                corners.clear();
                ids.clear();
                cv::aruco::detectMarkers(frame.pixels, cvDict, corners, ids, cvParams);
                fg.cpu += cpuMs() - t0;
                for (std::size_t i = 0; i < ids.size(); ++i)
                    dets.push_back(
                        {ids[i], {corners[i][0], corners[i][1], corners[i][2], corners[i][3]}});
            } else {
                const TrackingResult& r = trackers[static_cast<std::size_t>(d)]->track(frame);
                fg.cpu += cpuMs() - t0;
                fg.fullSearches += r.fullSearch ? 1 : 0;
                searchedWhole[static_cast<std::size_t>(d)] = r.fullSearch ? 1 : 0;
                for (const MarkerInfo& m : r.markers)
                    dets.push_back({m.id, m.corners});
            }
            ++fg.frames;
            for (const auto& [id, c] : dets) {
                const int m = moving::match(truth, id, c);
                if (m < 0)
                    ++fg.wrong;
                else
                    found[static_cast<std::size_t>(d)][static_cast<std::size_t>(m)] = 1;
            }
        }
        for (std::size_t m = 0; m < truth.size(); ++m)
            row.markers += truth[m].fullyVisible ? 1 : 0;
        for (int d = 0; d < kDetectors; ++d)
            for (std::size_t m = 0; m < truth.size(); ++m) {
                Figures& fg = row.f[static_cast<std::size_t>(d)];
                fg.found += found[static_cast<std::size_t>(d)][m];
                fg.cvOnly += found[kCv][m] && !found[static_cast<std::size_t>(d)][m];
            }
        for (int k = 0; k < 3; ++k) {
            const std::size_t d = static_cast<std::size_t>(k + 1);
            Figures& fg = row.f[d];
            std::vector<moving::LossRuns::Seen> seen;
            std::map<int, bool> now;
            for (std::size_t m = 0; m < truth.size(); ++m) {
                const bool ref = found[kFull][m], fast = found[d][m];
                seen.push_back({truth[m].id, ref, static_cast<bool>(fast)});
                promise[static_cast<std::size_t>(k)].marker(truth[m].id, fi, ref, fast,
                                                            searchedWhole[d] != 0);
                if (ref && !fast)
                    ++(had[static_cast<std::size_t>(k)][truth[m].id] ? fg.missTracked
                                                                     : fg.missUntracked);
                now[truth[m].id] = fast;
            }
            had[static_cast<std::size_t>(k)] = now;
            runs[static_cast<std::size_t>(k)].frame(seen);
            fg.missRecent = promise[static_cast<std::size_t>(k)].missedRecent;
            fg.missInFull = promise[static_cast<std::size_t>(k)].missedInFull;
            fg.longest = runs[static_cast<std::size_t>(k)].longest;
            fg.longestMisses = runs[static_cast<std::size_t>(k)].longestMisses;
        }
    }
    return row;
}

void header() {
    std::printf("%-34s %6s %6s %6s | %-19s | %-19s | %-19s | %-11s | %s\n", "", "marker", "full",
                "OpenCV", "fast 10 (default)", "fast 5", "fast 30", "wrong ids",
                "cpu ms/frame full fast10 fast5 fast30 OpenCV  full searches (fast 10)");
    std::printf("%-34s %6s %6s %6s | %-19s | %-19s | %-19s | %-11s |\n", "scenario / condition",
                "frames", "found", "found", "trk new run cv", "trk new run cv", "trk new run cv",
                "full f10 cv");
}

void print(const std::string& label, const Row& r) {
    std::printf("%-34s %6d %6d %6d", label.c_str(), r.markers, r.f[kFull].found, r.f[kCv].found);
    for (int d = 1; d <= 3; ++d) {
        const Figures& f = r.f[static_cast<std::size_t>(d)];
        std::printf(" | %3d %3d %3d %5d  ", f.missTracked, f.missUntracked, f.longest, f.cvOnly);
    }
    std::printf(" | %3d %3d %3d |", r.f[kFull].wrong, r.f[1].wrong, r.f[kCv].wrong);
    for (int d : {0, 1, 2, 3, 4}) {
        const Figures& f = r.f[static_cast<std::size_t>(d)];
        std::printf(" %6.2f", f.frames ? f.cpu / f.frames : 0.0);
    }
    std::printf("   %d/%d\n", r.f[1].fullSearches, r.f[1].frames);
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    const int frames = bench::intOption(argc, argv, "--frames", quick ? 8 : 40);
    const int seed = bench::intOption(argc, argv, "--seed", 1);
    cv::setNumThreads(1);
    const std::vector<std::string> dicts = {"DICT_4X4_50", "DICT_6X6_250"};
    std::vector<moving::Scenario> scenarios = moving::allScenarios();
    std::vector<moving::Condition> conds = {moving::Condition::Clean, moving::Condition::MotionBlur,
                                            moving::Condition::Noise4, moving::Condition::Jpeg75};
    // One scenario or condition alone (their indices in the lists above).
    const int onlyScenario = bench::intOption(argc, argv, "--scenario", -1);
    const int onlyCondition = bench::intOption(argc, argv, "--condition", -1);
    if (onlyScenario >= 0 && onlyScenario < static_cast<int>(scenarios.size()))
        scenarios = {scenarios[static_cast<std::size_t>(onlyScenario)]};
    if (onlyCondition >= 0 && onlyCondition < static_cast<int>(conds.size()))
        conds = {conds[static_cast<std::size_t>(onlyCondition)]};
    if (quick) {
        scenarios = {moving::Scenario::Fast, moving::Scenario::Joining};
        conds = {moving::Condition::Clean};
    }
    std::printf("moving sweep: 1920x1080 GRAY, %d frames per video, seed %d, %s; one thread.\n"
                "Misses are marker-frames a full search finds and the fast path does not: trk = "
                "the fast path had the marker in the previous frame (must be 0: it searches the "
                "whole frame at once), new = it did not (a new or lost marker: found at the next "
                "full search); run = longest such run in frames, "
                "from the miss until the fast path has the marker again (frames where the full "
                "search misses it too included); cv = marker-frames OpenCV's "
                "default finds and this setting misses.\n\n",
                frames, seed, "DICT_4X4_50 and DICT_6X6_250");
    header();
    Row total;
    std::map<int, Row> byCondition;
    for (moving::Scenario sc : scenarios)
        for (moving::Condition c : conds) {
            Row row;
            for (std::size_t di = 0; di < dicts.size(); ++di) {
                // The same video for a scenario, condition and dictionary
                // whether or not the others run.
                const unsigned videoSeed = static_cast<unsigned>(
                    seed + (static_cast<int>(sc) * 4 + static_cast<int>(c)) * 2 +
                    static_cast<int>(di));
                row.add(runVideo(moving::makeVideo(sc, dicts[di], frames, videoSeed), c,
                                 videoSeed * 31));
            }
            print(std::string(moving::name(sc)) + " / " + moving::name(c), row);
            std::fflush(stdout);
            byCondition[static_cast<int>(c)].add(row);
            total.add(row);
        }
    std::printf("\n");
    for (const auto& [c, row] : byCondition)
        print(std::string("all / ") + moving::name(static_cast<moving::Condition>(c)), row);
    print("all", total);
    std::printf("\n");
    for (int d = 1; d <= 3; ++d) {
        const Figures& f = total.f[static_cast<std::size_t>(d)];
        const int interval = kIntervals[d - 1];
        std::printf("fullsearchinterval %d: %d missed while tracked, %d new or lost (of them "
                    "%d seen in the last %d frames and %d in frames searched whole: both must be "
                    "0), longest run %d frames (under %d for markers a full search reads in "
                    "every frame; at most %d of a run's frames found by the full search), %d "
                    "wrong ids; cpu %.2f ms/frame against full %.2f (%.1fx) and OpenCV %.2f "
                    "(%.1fx)\n",
                    interval, f.missTracked, f.missUntracked, f.missRecent, interval, f.missInFull,
                    f.longest, interval, f.longestMisses, f.wrong, f.cpu / f.frames,
                    total.f[kFull].cpu / total.f[kFull].frames,
                    (total.f[kFull].cpu / total.f[kFull].frames) / (f.cpu / f.frames),
                    total.f[kCv].cpu / total.f[kCv].frames,
                    (total.f[kCv].cpu / total.f[kCv].frames) / (f.cpu / f.frames));
    }
    std::printf("full search: %d of %d marker-frames found, %d wrong ids; OpenCV default %d, %d "
                "wrong ids; markers OpenCV finds and the full search misses: %d\n",
                total.f[kFull].found, total.markers, total.f[kFull].wrong, total.f[kCv].found,
                total.f[kCv].wrong, total.f[kFull].cvOnly);
    return 0;
}
