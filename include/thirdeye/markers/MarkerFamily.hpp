// MarkerFamily: the black-and-white cells of every marker of a family, for
// drawing printable sheets — OpenCV ArUco dictionaries by their te::arucoDictionary
// name ("DICT_6X6_250", "DICT_APRILTAG_36h11", ...) and the AprilTag 3
// library's square families (tag16h5, tag25h9, tag36h10, tag36h11,
// tagStandard41h12, tagStandard52h13), whose codes come from libapriltag.
//
// Each marker is a square of cellsAcross() x cellsAcross() cells. Its
// nominal square — nominalCells() across, centred — is what detectors find
// and what "marker size" means everywhere in ThirdEye (tracker.patternwidth,
// AprilTag's tag size): the outer edge of the black border for ArUco and
// classic AprilTag families; for tagStandard41h12/52h13, whose data bits lie
// also outside the border, the edge between the black and the white border
// ring (the printed pattern is then 9/5 resp. 10/6 of the nominal size).
// The class is a cheap-to-copy handle (the codes are shared, immutable).
// The AprilTag families are one table (src/markers/MarkerFamily.cpp): the
// tracker's apriltag backend, its schema's allowed names and the boards'
// OpenCV dictionaries all come from it.
//
//   te::MarkerFamily f = te::MarkerFamily::byName("tag36h11");
//   cv::Mat1b black = f.cells(7);   // 1 = black cell, row 0 at the top
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct apriltag_family;

namespace te {

/// One marker family's cells, by name (see the top of this file).
class MarkerFamily {
public:
    /// An ArUco dictionary name (case-insensitive) or an AprilTag family name
    /// (as above, case-insensitive); throws te::Error listing both kinds.
    static MarkerFamily byName(const std::string& name);
    /// The AprilTag family names byName() accepts.
    static const std::vector<std::string>& aprilTagNames();
    /// The AprilTag families the tracker's apriltag backend detects, in the
    /// order its schema lists them (tag36h11 first).
    static const std::vector<std::string>& detectableAprilTagNames();

    /// The canonical name ("DICT_6X6_250", "tag36h11").
    const std::string& name() const;
    bool isAprilTag() const; ///< an AprilTag 3 family (tag36h11, ...), not an ArUco dictionary
    /// The libapriltag family (owned by this handle and its copies); null
    /// for ArUco dictionaries.
    apriltag_family* aprilTagFamily() const;
    /// AprilTag families: OpenCV's dictionary with the same codes
    /// ("DICT_APRILTAG_36h11"), empty when OpenCV has none. ArUco: name().
    std::string openCvDictionary() const;
    /// Number of markers: valid ids are 0 .. count()-1.
    int count() const;
    /// Cells across the drawn pattern.
    int cellsAcross() const;
    /// Cells across the nominal square (see above); <= cellsAcross().
    int nominalCells() const;
    /// The cells of marker `id` (cellsAcross() square, 1 = black); throws
    /// te::Error when `id` is outside 0 .. count()-1.
    cv::Mat1b cells(int id) const;

    struct Impl;

private:
    explicit MarkerFamily(std::shared_ptr<const Impl> impl) : m_impl(std::move(impl)) {}
    std::shared_ptr<const Impl> m_impl;
};

} // namespace te
