#include <algorithm>
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>
#include <cctype>
#include <cstdlib>
#include <opencv2/aruco.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>

namespace te {

struct MarkerFamily::Impl {
    std::string name;
    cv::Ptr<cv::aruco::Dictionary> aruco;     // ArUco families
    std::shared_ptr<apriltag_family_t> april; // AprilTag families
    int count = 0, cellsAcross = 0, nominalCells = 0;
};

namespace {

// The one table of AprilTag families.
struct AprilEntry {
    const char* name;
    apriltag_family_t* (*create)();
    void (*destroy)(apriltag_family_t*);
    const char* openCv; // OpenCV's dictionary with the same codes, or nullptr
    /// Position in the tracker's list of families (the order its schema and
    /// docs/configuration.md show); 0: not offered to the apriltag backend.
    int detectOrder;
};

const AprilEntry kApril[] = {
    {"tag16h5", tag16h5_create, tag16h5_destroy, "DICT_APRILTAG_16h5", 3},
    {"tag25h9", tag25h9_create, tag25h9_destroy, "DICT_APRILTAG_25h9", 2},
    {"tag36h10", tag36h10_create, tag36h10_destroy, "DICT_APRILTAG_36h10", 0},
    {"tag36h11", tag36h11_create, tag36h11_destroy, "DICT_APRILTAG_36h11", 1},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy, nullptr, 4},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy, nullptr, 0},
};

const AprilEntry* aprilEntry(const std::string& name) {
    for (const auto& e : kApril)
        if (name == e.name)
            return &e;
    return nullptr;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// Drawn square of an AprilTag family inside apriltag_to_image()'s
// total_width grid: classic families have an always-white outer ring there.
int aprilDrawnCells(const apriltag_family_t& f) {
    return f.reversed_border ? f.total_width : f.width_at_border;
}

} // namespace

const std::vector<std::string>& MarkerFamily::aprilTagNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& e : kApril)
            n.emplace_back(e.name);
        return n;
    }();
    return names;
}

const std::vector<std::string>& MarkerFamily::detectableAprilTagNames() {
    static const std::vector<std::string> names = [] {
        std::vector<const AprilEntry*> offered;
        for (const auto& e : kApril)
            if (e.detectOrder > 0)
                offered.push_back(&e);
        std::sort(offered.begin(), offered.end(), [](const AprilEntry* a, const AprilEntry* b) {
            return a->detectOrder < b->detectOrder;
        });
        std::vector<std::string> n;
        for (const auto* e : offered)
            n.emplace_back(e->name);
        return n;
    }();
    return names;
}

MarkerFamily MarkerFamily::byName(const std::string& name) {
    auto impl = std::make_shared<Impl>();
    for (const auto& e : kApril) {
        if (lower(name) != lower(e.name))
            continue;
        impl->name = e.name;
        impl->april = std::shared_ptr<apriltag_family_t>(e.create(), e.destroy);
        impl->count = static_cast<int>(impl->april->ncodes);
        impl->cellsAcross = aprilDrawnCells(*impl->april);
        impl->nominalCells = impl->april->width_at_border;
        return MarkerFamily(std::move(impl));
    }
    const auto& arucoNames = arucoDictionaryNames();
    for (const auto& n : arucoNames) {
        if (lower(n) != lower(name))
            continue;
        impl->name = n;
        impl->aruco = arucoDictionary(n);
        impl->count = impl->aruco->bytesList.rows;
        impl->cellsAcross = impl->aruco->markerSize + 2; // one black border bit each side
        impl->nominalCells = impl->cellsAcross;
        return MarkerFamily(std::move(impl));
    }
    std::string list;
    for (const auto& n : arucoNames)
        list += (list.empty() ? "" : ", ") + n;
    std::string april;
    for (const auto& n : aprilTagNames())
        april += (april.empty() ? "" : ", ") + n;
    throw Error("unknown marker dictionary '" + name + "'; ArUco dictionaries: " + list +
                "; AprilTag families: " + april);
}

const std::string& MarkerFamily::name() const {
    return m_impl->name;
}
bool MarkerFamily::isAprilTag() const {
    return m_impl->april != nullptr;
}
apriltag_family* MarkerFamily::aprilTagFamily() const {
    return m_impl->april.get();
}
std::string MarkerFamily::openCvDictionary() const {
    if (!m_impl->april)
        return m_impl->name;
    const AprilEntry* e = aprilEntry(m_impl->name);
    return e && e->openCv ? e->openCv : "";
}
int MarkerFamily::count() const {
    return m_impl->count;
}
int MarkerFamily::cellsAcross() const {
    return m_impl->cellsAcross;
}
int MarkerFamily::nominalCells() const {
    return m_impl->nominalCells;
}

cv::Mat1b MarkerFamily::cells(int id) const {
    if (id < 0 || id >= m_impl->count)
        throw Error("marker id " + std::to_string(id) + " is out of range for " + m_impl->name +
                    " (ids 0.." + std::to_string(m_impl->count - 1) + ")");
    const int n = m_impl->cellsAcross;
    cv::Mat1b out(n, n, uchar(0));
    if (m_impl->aruco) {
        // getBitsFromByteList gives 1 for white bits; the border ring stays black.
        const int bits = m_impl->aruco->markerSize;
        cv::Mat inner = cv::aruco::Dictionary::getBitsFromByteList(
            m_impl->aruco->bytesList.rowRange(id, id + 1), bits);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const bool border = x == 0 || y == 0 || x == n - 1 || y == n - 1;
                out(y, x) = border ? 1 : (inner.at<uchar>(y - 1, x - 1) ? 0 : 1);
            }
        return out;
    }
    image_u8_t* im = apriltag_to_image(m_impl->april.get(), id); // 0 = black, 255 = white
    const int off = (im->width - n) / 2;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            out(y, x) = im->buf[(y + off) * im->stride + x + off] ? 0 : 1;
    // image_u8_destroy lives in libapriltag-utils, which pkg-config does not
    // link; the image is two calloc'd blocks (apriltag's image_u8_create).
    std::free(im->buf);
    std::free(im);
    return out;
}

} // namespace te
