// The video fast path (tracker.video) against a full search of every frame
// on a sampled moving sweep (bench_tracking_moving runs it whole; the paths
// here come from seeds the benchmark does not use). What the fast path
// promises, frame by frame: a marker that a full search finds is not missed
// if the fast path had it in the last fullsearchinterval frames, nor in a
// frame the fast path searched whole; so a new marker (or one lost for
// longer) is found at the next full search of a frame where it can be read,
// within fullsearchinterval - 1 frames when it can be read in every frame.
// And the fast path reports no id that is not shown.
#include "MovingSweep.hpp"

#include <gtest/gtest.h>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {
namespace {

struct Parity {
    int referenceFound = 0; // marker-frames the full search found
    int missedTracked = 0;  // ... that the fast path had one frame before and missed
    int missedNew = 0;      // ... that it did not have and missed
    int longest = 0;        // longest run of such frames
    int wrong = 0;          // fast-path detections of no shown marker
    int fastFrames = 0;     // frames the fast path did not search whole
    int missedRecent = 0;   // missed, but the fast path had it <= interval frames ago
    int missedInFull = 0;   // missed in a frame the fast path searched whole
    int recovered = 0;      // found again after a frame or more without it
};

Parity compare(moving::Scenario sc, const std::string& dict, moving::Condition cond,
               std::uint64_t seed, int interval, int frames) {
    const moving::Video v = moving::makeVideo(sc, dict, frames, seed);
    moving::Renderer renderer(dict);
    auto full = moving::makeTracker(dict, 0);
    auto fast = moving::makeTracker(dict, interval);
    moving::LossRuns runs;
    std::map<int, bool> had;
    moving::PromiseCheck promise(interval);
    Parity p;
    for (std::size_t fi = 0; fi < v.frames.size(); ++fi) {
        const auto& truth = v.frames[fi];
        Frame f;
        f.pixels = renderer.render(truth, cond, static_cast<unsigned>(seed + fi));
        f.format = PixelFormat::GRAY;
        f.size = v.image;
        f.index = static_cast<std::int64_t>(fi);
        f.mediaTime = static_cast<double>(fi) / 30;
        std::vector<char> ref(truth.size(), 0), got(truth.size(), 0);
        for (const MarkerInfo& m : full->track(f).markers) {
            const int i = moving::match(truth, m.id, m.corners);
            if (i >= 0)
                ref[static_cast<std::size_t>(i)] = 1;
        }
        const TrackingResult& r = fast->track(f);
        p.fastFrames += r.fullSearch ? 0 : 1;
        for (const MarkerInfo& m : r.markers) {
            const int i = moving::match(truth, m.id, m.corners);
            if (i >= 0)
                got[static_cast<std::size_t>(i)] = 1;
            else
                ++p.wrong;
        }
        std::vector<moving::LossRuns::Seen> seen;
        std::map<int, bool> now;
        for (std::size_t i = 0; i < truth.size(); ++i) {
            p.referenceFound += ref[i];
            promise.marker(truth[i].id, fi, ref[i] != 0, got[i] != 0, r.fullSearch);
            if (ref[i] && !got[i])
                ++(had[truth[i].id] ? p.missedTracked : p.missedNew);
            seen.push_back({truth[i].id, ref[i] != 0, got[i] != 0});
            now[truth[i].id] = got[i] != 0;
        }
        had = now;
        runs.frame(seen);
    }
    p.longest = runs.longest;
    p.missedRecent = promise.missedRecent;
    p.missedInFull = promise.missedInFull;
    p.recovered = promise.recovered;
    return p;
}

struct Case {
    moving::Scenario scenario;
    const char* dictionary;
    moving::Condition condition;
    std::uint64_t seed = 0; // 0: the next of the test's own
};

// readableEveryFrame: the cases' markers can be read in every frame (no
// heavy blur), so no new marker's run may reach the interval either.
void expectParity(const std::vector<Case>& cases, int interval, int frames,
                  bool readableEveryFrame = true, Parity* total = nullptr) {
    std::uint64_t seed = 1000; // the benchmark's seeds start at 1
    for (const Case& c : cases) {
        const std::uint64_t videoSeed = c.seed ? c.seed : seed++;
        const Parity p =
            compare(c.scenario, c.dictionary, c.condition, videoSeed, interval, frames);
        const std::string what = std::string(moving::name(c.scenario)) + ", " + c.dictionary +
                                 ", " + moving::name(c.condition) + ", seed " +
                                 std::to_string(videoSeed) + ", fullsearchinterval " +
                                 std::to_string(interval);
        // The sweep must show markers, and the fast path must be in use.
        EXPECT_GT(p.referenceFound, frames / 2) << what;
        EXPECT_GT(p.fastFrames, 0) << what;
        EXPECT_EQ(p.missedTracked, 0) << what;
        EXPECT_EQ(p.missedRecent, 0) << what << ": lost markers missed";
        EXPECT_EQ(p.missedInFull, 0) << what;
        if (readableEveryFrame) {
            EXPECT_LT(p.longest, interval) << what << ": " << p.missedNew << " new or lost misses";
        }
        EXPECT_EQ(p.wrong, 0) << what;
        if (total)
            total->recovered += p.recovered;
    }
}

TEST(VideoParity, FastPathKeepsWhatAFullSearchFinds) {
    expectParity({{moving::Scenario::Fast, "DICT_4X4_50", moving::Condition::MotionBlur},
                  {moving::Scenario::Jerky, "DICT_6X6_250", moving::Condition::Clean},
                  {moving::Scenario::Zoom, "DICT_4X4_50", moving::Condition::Noise4},
                  {moving::Scenario::Spin, "DICT_6X6_250", moving::Condition::Jpeg75},
                  {moving::Scenario::Tilt, "DICT_4X4_50", moving::Condition::Clean},
                  {moving::Scenario::Border, "DICT_6X6_250", moving::Condition::Clean}},
                 10, 30);
    // Blurred by motion, a new marker may be readable in a few frames only:
    // on seed 1006 a full search of every frame reads id 226 in frames 1, 4,
    // 24 and 25 of 30, and the fast path's full searches (0, 8, 11, 12, 16,
    // 26) fall on none of them, so its run is not bounded by the interval.
    expectParity({{moving::Scenario::Several, "DICT_6X6_250", moving::Condition::MotionBlur, 1006}},
                 10, 30, false);
}

// Markers lost for a frame or two among tracked ones (three fast, blurred
// markers: a full search finds each in most frames, not all) must come back
// in the first frame a full search finds them in, not at the next periodic
// full search. Seeds 75 and 76 are the benchmark's videos of this case,
// where fullsearchinterval 10 lost one for 28 frames before the lost
// markers' regions were searched. The run length is not bounded here: a
// marker that first shows in such a video is read only in some frames, and
// in the WASM build the periodic full searches of seed 76 fall on none of
// them (an 11-frame run; 7 natively).
TEST(VideoParity, LostMarkersAreSearchedAgainAtOnce) {
    Parity total;
    expectParity({{moving::Scenario::Several, "DICT_4X4_50", moving::Condition::MotionBlur, 75},
                  {moving::Scenario::Several, "DICT_6X6_250", moving::Condition::MotionBlur, 76},
                  {moving::Scenario::Several, "DICT_4X4_50", moving::Condition::MotionBlur},
                  {moving::Scenario::Several, "DICT_4X4_50", moving::Condition::Jpeg75}},
                 10, 40, false, &total);
    EXPECT_GT(total.recovered, 0) << "the videos must lose and find markers again";
}

// New markers: a marker joining tracked ones, and one that jumps around,
// with the default interval and a short one.
TEST(VideoParity, NewMarkersAreFoundByTheNextFullSearch) {
    const std::vector<Case> cases = {
        {moving::Scenario::Joining, "DICT_4X4_50", moving::Condition::Clean},
        {moving::Scenario::Sudden, "DICT_6X6_250", moving::Condition::Noise4}};
    expectParity(cases, 10, 36);
    expectParity(cases, 4, 24);
}

} // namespace
} // namespace te
