// SheetLayout: where every marker, chessboard square, cut mark and line of
// text of a printable sheet goes, in millimetres from the top-left corner of
// the paper — computed once, then drawn by SheetWriter into PDF, SVG or PNG
// (the same drawing for each, so a rasterised PNG tests what the PDF prints).
//
// Two kinds of sheet:
//  - markers: single markers (ArUco dictionary or AprilTag family, see
//    MarkerFamily), each inside a white quiet zone, with its id below and cut
//    marks around, as many pages as the ids need;
//  - boards: one ArUco grid board, ChArUco board or plain chessboard centred
//    on one page; grid and ChArUco sheets carry the BoardDefinition that the
//    tracker's board option reads (written beside the sheet as .plf).
// Every page has a footer with the printed size and a 100 mm scale bar so the
// user can check that the printer did not scale the page.
//
// Layout functions throw te::Error for what the user must change: an unknown
// dictionary, an id out of range, a size that does not fit (with the largest
// that does).
//
//   te::SheetOptions o;  o.family = "DICT_6X6_250";  o.ids = te::parseIdList("0-9,12");
//   o.markerSide = 50;   o.paper = te::paperSize("A4");
//   te::SheetLayout sheet = te::layoutMarkerSheet(o);
//   te::writeSheet(sheet, "markers.pdf");            // SheetWriter.hpp
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <thirdeye/core/EnumNames.hpp>
#include <thirdeye/markers/Board.hpp>
#include <vector>

namespace te {

/// A paper format: its name and portrait size.
struct PaperSize {
    std::string name = "A4"; ///< as given ("A4", "100x150")
    ///@{
    /// mm, portrait
    double width = 210, height = 297;
    ///@}
};

/// "A3", "A4", "A5", "Letter", "Legal" (any case) or a custom "<w>x<h>" in
/// millimetres ("100x150"); te::Error listing the accepted forms otherwise.
PaperSize paperSize(const std::string& spec);

/// Ids as "7", "0-9", "0-9,12,20-23" (ascending ranges, no spaces needed);
/// te::Error naming the bad part otherwise. Order is kept, duplicates too.
std::vector<int> parseIdList(const std::string& spec);

/// White border around each marker, in millimetres or in marker cells (bits).
struct QuietZone {
    double value = 2;   ///< the width, in the unit below
    bool inBits = true; ///< value in marker cells; false: in mm
};
/// "2bits", "1bit", "5mm" (a unit is required); te::Error otherwise.
QuietZone parseQuietZone(const std::string& spec);

/// A sheet of single markers (`thirdeye markers`).
struct SheetOptions {
    std::string family = "DICT_6X6_250"; ///< MarkerFamily name
    std::vector<int> ids = {0};          ///< markers to print, in order (parseIdList())
    double markerSide = 50;              ///< mm, the nominal square (see MarkerFamily.hpp)
    PaperSize paper;                     ///< paper format (paperSize())
    bool landscape = false;              ///< turn the paper
    double margin = 10;                  ///< mm on every side of the paper, left empty
    QuietZone quietZone;                 ///< white around each marker, inside its cut marks
    double spacing = 6;                  ///< mm between neighbouring cut boxes
    bool cutMarks = true; ///< corner marks around each marker's box (need spacing >= 1 mm)
    bool labels = true;   ///< "id 12" under each marker
    double labelSize = 3; ///< mm, text height of labels and footer
};

enum class SheetBoardKind { Grid, Charuco, Chessboard };
template <>
struct EnumNames<SheetBoardKind> {
    static constexpr const char* kind = "board kind";
    static constexpr EnumName<SheetBoardKind> table[] = {
        {SheetBoardKind::Grid, "grid"},
        {SheetBoardKind::Charuco, "charuco"},
        {SheetBoardKind::Chessboard, "chessboard"}};
};

/// A printable board (`thirdeye markers --board`).
struct BoardSheetOptions {
    SheetBoardKind kind = SheetBoardKind::Grid; ///< grid of markers, ChArUco or chessboard
    std::string dictionary = "DICT_6X6_250";    ///< ArUco dictionary (grid, charuco)
    int columns = 5;        ///< markers (grid) or squares (charuco, chessboard) along x
    int rows = 7;           ///< along y
    double markerSide = 40; ///< mm: grid and charuco marker side
    double separation = 10; ///< mm: grid gap between markers
    double squareSide = 30; ///< mm: charuco / chessboard square side
    int firstId = 0;        ///< grid: id of the top-left marker
    PaperSize paper;        ///< paper format (paperSize())
    bool landscape = false; ///< turn the paper
    bool autoRotate = true; ///< turn the page when the board fits only that way
    double margin = 10;     ///< mm on every side of the paper
    double quietZone = 10;  ///< mm of white around the board, inside the cut marks
    bool cutMarks = true;   ///< corner marks around the board
    double labelSize = 3;   ///< mm, caption and footer text

    /// The tracker's definition of this board (metres); grid and charuco only.
    BoardDefinition definition() const;
};

/// One marker drawn on a page.
struct SheetMarker {
    int id = 0;      ///< its id in SheetOptions::family
    cv::Rect2d box;  ///< the drawn pattern, mm
    cv::Mat1b cells; ///< 1 = black; cells.cols across box.width
};

/// One line of text on a page.
struct SheetText {
    /// Where `at` is on the text's baseline.
    enum class Align { Left, Centre, Right };
    std::string text;          ///< UTF-8
    cv::Point2d at;            ///< baseline anchor, mm
    double size = 3;           ///< mm
    Align align = Align::Left; ///< `at` is the left end, centre or right end
    double maxWidth = 0;       ///< mm; longer text is drawn smaller to fit (0: no limit)
};

/// One straight line on a page (cut marks, outlines).
struct SheetLine {
    ///@{
    /// End points, mm
    cv::Point2d from, to;
    ///@}
    double width = 0.2; ///< mm
    double grey = 0.0;  ///< 0 black .. 1 white
};

/// What one page holds, in mm from its top-left corner.
struct SheetPage {
    std::vector<SheetMarker> markers; ///< marker patterns
    std::vector<cv::Rect2d> squares;  ///< black chessboard squares, mm
    std::vector<SheetLine> lines;     ///< cut marks and outlines
    std::vector<SheetText> texts;     ///< labels, captions and the footer
};

/// Every page of a sheet, laid out (SheetWriter.hpp draws it).
struct SheetLayout {
    cv::Size2d paper;                     ///< mm as printed (landscape already applied)
    std::string paperName;                ///< "A4 portrait"
    std::vector<SheetPage> pages;         ///< in print order
    std::optional<BoardDefinition> board; ///< grid/charuco: written beside as .plf
    double markerSide = 0;                ///< mm, nominal marker side (0 for a chessboard)
    std::string summary;                  ///< one line for the log
    std::vector<std::string> hints;       ///< what to do next (e.g. the calibrate command)
};

SheetLayout layoutMarkerSheet(const SheetOptions& options);
SheetLayout layoutBoardSheet(const BoardSheetOptions& options);

} // namespace te
