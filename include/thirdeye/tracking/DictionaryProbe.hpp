// DictionaryProbe: which ArUco dictionary the markers in some frames are
// from. Behind `tracker.aruco.dictionary = auto` (the aruco backend probes
// the first frames and keeps the dictionary the probe decides on) and
// behind the hint `thirdeye track` gives when it found no marker.
//
// Each probed frame is searched once per family — DICT_4X4_1000,
// DICT_5X5_1000, DICT_6X6_1000, DICT_7X7_1000, DICT_ARUCO_ORIGINAL and
// OpenCV's four AprilTag dictionaries — with exact decodes only (no error
// correction: a corrected read of a random square is the usual false id),
// and a decode counts only when the quad reads cleanly as that family's
// grid: warped to 8 px per cell and binarised, the cells are on average at
// least 90 % one colour (real markers measured 0.93-1.0; 4x4 decodes of
// finer markers mostly 0.78-0.87).
// A candidate that decodes in several families counts for the one with the
// most data bits (then the fewest codes): a chance exact match of 36 bits
// is far less likely than one of 16. The smaller dictionaries of a family
// (DICT_4X4_50 ... _250) hold the first codes of its largest one, so a vote
// names the smallest dictionary that holds every id seen.
//
// The rule (decision()): a family is chosen once its decodes show two
// different ids, or one id in three probed frames, and it has at least
// twice the decodes (frame, id pairs) of any other family. So one false
// decode never chooses a dictionary, and neither do two families that
// both decode now and then; marker-free input chooses none.
//
//   te::DictionaryProbe probe(options);           // tracker options: thresholds, border
//   for (const te::Frame& f : frames) probe.add(f);
//   if (auto v = probe.decision()) std::cout << v->dictionary;   // "DICT_4X4_50"
//   std::cout << probe.hint();   // "candidates decode as DICT_4X4_50 (12 frames)"
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <string>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <vector>

namespace te {

/// What the probe found of one family.
struct DictionaryVote {
    /// The smallest predefined dictionary holding every id seen ("DICT_4X4_50").
    std::string dictionary;
    /// The family's largest dictionary, the one searched ("DICT_4X4_1000").
    std::string family;
    /// Probed frames in which at least one candidate decoded in it.
    int frames = 0;
    /// Decodes counted: (frame, id) pairs, an id twice in one frame once.
    int decodes = 0;
    /// The ids decoded.
    std::set<int> ids;
};

/// Votes for the ArUco dictionary of the markers in the frames given (see above).
class DictionaryProbe {
public:
    /// Searches with `options.aruco`'s detection settings (thresholds, ArUco3
    /// mode, inverted markers) and `options.borderWidth`; its dictionary and
    /// error correction are not used.
    explicit DictionaryProbe(const TrackerOptions& options);
    ~DictionaryProbe();
    DictionaryProbe(DictionaryProbe&&) noexcept;            ///< moves the votes and searches
    DictionaryProbe& operator=(DictionaryProbe&&) noexcept; ///< moves the votes and searches

    /// Probes one grey image (CV_8UC1).
    void add(const cv::Mat& gray);
    /// Probes one frame of any pixel format (converted to grey first); an
    /// empty frame is not counted.
    void add(const Frame& frame);

    /// Frames probed so far.
    int framesProbed() const;
    /// The families that decoded anything, most decodes first.
    std::vector<DictionaryVote> votes() const;
    /// The family the rule above chooses, or nothing (yet).
    std::optional<DictionaryVote> decision() const;
    /// "candidates decode as DICT_4X4_50 (12 frames), DICT_APRILTAG_36h11
    /// (1 frame)"; empty when nothing decoded.
    std::string hint() const;

    /// The families searched, in the order above.
    static const std::vector<std::string>& families();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace te
