// Board: a planar set of markers with one common coordinate system — an
// ArUco grid board or a ChArUco board — as the configuration describes it,
// and the OpenCV board object that detection and drawing use.
//
// The tracker estimates one pose from every visible marker of the board;
// `thirdeye markers` writes the same keys beside the sheet it prints, so a
// printed board and the tracker agree by construction:
//
//   tracker = { board = { type = grid;             # none | grid | charuco
//                         dictionary = DICT_6X6_250;
//                         columns = 5;             # markers (grid) or squares (charuco) along x
//                         rows = 7;                # along y
//                         markersize = 0.04;       # marker side, metres
//                         separation = 0.01;       # grid only: gap between markers, metres
//                         squaresize = 0.04;       # charuco only: chessboard square side, metres
//                         firstid = 0;             # grid only: id of the first marker
//                       } }
//
//   te::BoardDefinition def = te::boardDefinition(pl);   // reads tracker.board.*
//   te::validateBoard(def);                              // throws te::Error naming the key
//   cv::Ptr<cv::aruco::Board> board = te::makeBoard(def);
//
// Board coordinates (what the tracker reports): origin at the centre of the
// printed pattern (marker grid or chessboard), x to the right along the
// columns, y up along the rows (row 0, holding the first id, is the top
// row), z out of the board towards the viewer — the single-marker
// convention, scaled up. Units are those of markersize (metres by
// convention). OpenCV 4.6's own board objects (makeBoard) use another frame
// (origin at the top-left corner, y down, z into the board);
// boardFromOpenCv() converts their points.
#pragma once

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/EnumNames.hpp>

namespace te {

enum class BoardType { None, Grid, Charuco };

template <>
struct EnumNames<BoardType> {
    static constexpr const char* kind = "board type";
    static constexpr EnumName<BoardType> table[] = {
        {BoardType::None, "none"}, {BoardType::Grid, "grid"}, {BoardType::Charuco, "charuco"}};
};

/// A board of markers as the configuration describes it (tracker.board.*).
struct BoardDefinition {
    BoardType type = BoardType::None;        ///< none: no board
    std::string dictionary = "DICT_6X6_250"; ///< marker dictionary by name (markers/Dictionary.hpp)
    int columns = 5;          ///< markers (grid) or chessboard squares (charuco) along x
    int rows = 7;             ///< along y
    double markerSize = 0.04; ///< marker side (black square), metres
    double separation = 0.01; ///< grid: gap between neighbouring markers, metres
    double squareSize = 0.04; ///< charuco: chessboard square side, metres
    int firstId = 0;          ///< grid: id of the top-left marker; ids grow along rows

    /// Markers on the board: columns*rows (grid), the white squares (charuco).
    int markerCount() const;
    /// First and last marker id used (charuco ids start at 0).
    int firstMarkerId() const { return type == BoardType::Grid ? firstId : 0; }
    /// The last marker id used.
    int lastMarkerId() const { return firstMarkerId() + markerCount() - 1; }
    /// Width x height of the printed pattern (marker grid or chessboard), metres.
    cv::Size2d extent() const;
};

/// The rigid transform from the coordinates of `board` (made by makeBoard
/// from `def`: its objPoints and, for ChArUco, chessboardCorners) to board
/// coordinates as described at the top of this file.
cv::Matx44d boardFromOpenCv(const BoardDefinition& def, const cv::aruco::Board& board);

class Binder;
/// Declares or reads the keys `type` ... `firstid` under b's prefix (and
/// documents that group); when reading, then validateBoard(def, b.prefix()).
void describe(Binder& b, BoardDefinition& def);
/// Declares the keys `<prefix>.type` ... `<prefix>.firstid` (default prefix
/// "tracker.board", which declareTrackerParameters uses).
void declareBoardParameters(Schema& schema, const std::string& prefix = "tracker.board");
/// Reads a board from validated parameters, then validateBoard(def, prefix).
BoardDefinition boardDefinition(const ParameterList& pl,
                                const std::string& prefix = "tracker.board");
/// Throws te::Error naming `<prefix>.<key>` when the board cannot exist:
/// unknown dictionary (listing the valid names), ids that do not fit the
/// dictionary, a charuco marker not smaller than its square, sizes <= 0.
/// A board of type none is always valid.
void validateBoard(const BoardDefinition& def, const std::string& prefix = "tracker.board");

/// The OpenCV board (a GridBoard or CharucoBoard) for `def`, validated first;
/// nullptr for type none.
cv::Ptr<cv::aruco::Board> makeBoard(const BoardDefinition& def,
                                    const std::string& prefix = "tracker.board");

} // namespace te
