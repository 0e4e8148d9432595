#include "ArucoBackend.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <opencv2/imgproc.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DictionaryProbe.hpp>

namespace te {

namespace {

// The smaller dictionaries of each family, smallest first (their codes are
// the first ones of the largest, checked by DictionaryProbeTest).
const std::map<std::string, std::vector<std::string>>& subsets() {
    static const std::map<std::string, std::vector<std::string>> s = {
        {"DICT_4X4_1000", {"DICT_4X4_50", "DICT_4X4_100", "DICT_4X4_250", "DICT_4X4_1000"}},
        {"DICT_5X5_1000", {"DICT_5X5_50", "DICT_5X5_100", "DICT_5X5_250", "DICT_5X5_1000"}},
        {"DICT_6X6_1000", {"DICT_6X6_50", "DICT_6X6_100", "DICT_6X6_250", "DICT_6X6_1000"}},
        {"DICT_7X7_1000", {"DICT_7X7_50", "DICT_7X7_100", "DICT_7X7_250", "DICT_7X7_1000"}}};
    return s;
}

std::string smallestHolding(const std::string& family, int maxId) {
    const auto it = subsets().find(family);
    if (it == subsets().end())
        return family;
    for (const std::string& name : it->second)
        if (maxId < arucoDictionary(name)->bytesList.rows)
            return name;
    return family;
}

// Decodes whose cells read less cleanly than this (cellPurity) are not counted.
constexpr double kMinPurity = 0.9;

bool inside(const std::array<cv::Point2f, 4>& quad, cv::Point2f p) {
    return cv::pointPolygonTest(std::vector<cv::Point2f>(quad.begin(), quad.end()), p, false) >= 0;
}

cv::Point2f centreOf(const Detection& d) {
    return (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]) * 0.25f;
}

// How cleanly the quad reads as `cells` x `cells` cells: the marker warped to
// 8 px per cell and binarised (Otsu), each cell's share of its majority
// colour over its inner 6x6 px, averaged. A marker of that grid reads near 1;
// a marker of a finer grid (a 6x6 marker decoded as 4x4) straddles cells and
// reads lower. `canonical` and `binary` are reused.
double cellPurity(const cv::Mat& gray, const Detection& d, int cells, cv::Mat& canonical,
                  cv::Mat& binary) {
    const int px = 8, side = cells * px;
    const std::array<cv::Point2f, 4> dst = {
        cv::Point2f(-0.5f, -0.5f), cv::Point2f(side - 0.5f, -0.5f),
        cv::Point2f(side - 0.5f, side - 0.5f), cv::Point2f(-0.5f, side - 0.5f)};
    const cv::Mat H = cv::getPerspectiveTransform(d.corners.data(), dst.data());
    cv::warpPerspective(gray, canonical, H, cv::Size(side, side), cv::INTER_LINEAR);
    cv::threshold(canonical, binary, 125, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    double sum = 0;
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) {
            const double white =
                cv::countNonZero(binary(cv::Rect(x * px + 1, y * px + 1, px - 2, px - 2))) /
                static_cast<double>((px - 2) * (px - 2));
            sum += std::max(white, 1 - white);
        }
    return sum / (cells * cells);
}

} // namespace

struct DictionaryProbe::Impl {
    struct Family {
        std::string name;
        int bits = 0, codes = 0, borderBits = 1;
        std::unique_ptr<ArucoBackend> backend;
        std::vector<Detection> found; // this frame's
        DictionaryVote vote;
    };
    std::vector<Family> families; // strongest first: most bits, then fewest codes
    int frames = 0;
    Frame grayFrame;
    cv::Mat canonical, binary; // cellPurity()'s
};

const std::vector<std::string>& DictionaryProbe::families() {
    static const std::vector<std::string> f = {
        "DICT_4X4_1000",      "DICT_5X5_1000",       "DICT_6X6_1000",
        "DICT_7X7_1000",      "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_16h5",
        "DICT_APRILTAG_25h9", "DICT_APRILTAG_36h10", "DICT_APRILTAG_36h11"};
    return f;
}

DictionaryProbe::DictionaryProbe(const TrackerOptions& options) : m_impl(std::make_unique<Impl>()) {
    for (const std::string& name : families()) {
        Impl::Family f;
        f.name = name;
        const auto dict = arucoDictionary(name);
        f.bits = dict->markerSize;
        f.codes = dict->bytesList.rows;
        ArucoOptions a = options.aruco;
        a.dictionary = name;
        a.errorCorrectionRate = 0; // exact decodes only
        a.borderBits = arucoBorderBits(options.borderWidth, f.bits);
        f.borderBits = a.borderBits;
        f.backend = std::make_unique<ArucoBackend>(a);
        f.vote.family = name;
        m_impl->families.push_back(std::move(f));
    }
    std::stable_sort(m_impl->families.begin(), m_impl->families.end(),
                     [](const Impl::Family& a, const Impl::Family& b) {
                         return a.bits != b.bits ? a.bits > b.bits : a.codes < b.codes;
                     });
}

DictionaryProbe::~DictionaryProbe() = default;
DictionaryProbe::DictionaryProbe(DictionaryProbe&&) noexcept = default;
DictionaryProbe& DictionaryProbe::operator=(DictionaryProbe&&) noexcept = default;

void DictionaryProbe::add(const cv::Mat& gray) {
    CV_Assert(gray.type() == CV_8UC1);
    ++m_impl->frames;
    auto& fam = m_impl->families;
    for (auto& f : fam) {
        f.found.clear();
        f.backend->detect(gray, 0, {0, 0}, f.found);
        // Measured: real markers read 0.93-1.0 (small ChArUco markers in
        // choriginal.jpg lowest), 4x4 decodes of 6x6 markers and of the
        // old-dictionary markers of gboriginal.png 0.78-0.87 (a few 0.97+).
        std::erase_if(f.found, [&](const Detection& d) {
            return cellPurity(gray, d, f.bits + 2 * f.borderBits, m_impl->canonical,
                              m_impl->binary) < kMinPurity;
        });
    }
    // A candidate read by a stronger family (earlier in the list) does not
    // count for a weaker one.
    for (std::size_t i = 1; i < fam.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            std::erase_if(fam[i].found, [&](const Detection& weak) {
                const cv::Point2f c = centreOf(weak);
                for (const Detection& strong : fam[j].found)
                    if (inside(strong.corners, c) || inside(weak.corners, centreOf(strong)))
                        return true;
                return false;
            });
    for (auto& f : fam) {
        if (f.found.empty())
            continue;
        std::set<int> ids;
        for (const Detection& d : f.found)
            ids.insert(d.id);
        ++f.vote.frames;
        f.vote.decodes += static_cast<int>(ids.size());
        f.vote.ids.insert(ids.begin(), ids.end());
        f.vote.dictionary = smallestHolding(f.name, *f.vote.ids.rbegin());
    }
}

void DictionaryProbe::add(const Frame& frame) {
    if (frame.empty())
        return;
    if (frame.format == PixelFormat::GRAY) {
        add(frame.pixels);
        return;
    }
    convertFrame(frame, PixelFormat::GRAY, m_impl->grayFrame);
    add(m_impl->grayFrame.pixels);
}

int DictionaryProbe::framesProbed() const {
    return m_impl->frames;
}

std::vector<DictionaryVote> DictionaryProbe::votes() const {
    std::vector<DictionaryVote> v;
    for (const auto& f : m_impl->families)
        if (f.vote.decodes > 0)
            v.push_back(f.vote);
    std::stable_sort(v.begin(), v.end(), [](const DictionaryVote& a, const DictionaryVote& b) {
        return a.decodes > b.decodes;
    });
    return v;
}

std::optional<DictionaryVote> DictionaryProbe::decision() const {
    const std::vector<DictionaryVote> v = votes();
    if (v.empty())
        return std::nullopt;
    const DictionaryVote& lead = v[0];
    const int runnerUp = v.size() > 1 ? v[1].decodes : 0;
    const bool enough = lead.ids.size() >= 2 || lead.decodes >= 3;
    if (!enough || lead.decodes < 2 * runnerUp || lead.decodes == runnerUp)
        return std::nullopt;
    return lead;
}

std::string DictionaryProbe::hint() const {
    std::string s;
    for (const DictionaryVote& v : votes())
        s += (s.empty() ? "candidates decode as " : ", ") + v.dictionary + " (" +
             std::to_string(v.frames) + (v.frames == 1 ? " frame)" : " frames)");
    return s;
}

} // namespace te
