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

struct PaperSize {
    std::string name = "A4";
    double width = 210, height = 297; // mm, portrait
};

/// "A3", "A4", "A5", "Letter", "Legal" (any case) or a custom "<w>x<h>" in
/// millimetres ("100x150"); te::Error listing the accepted forms otherwise.
PaperSize paperSize(const std::string& spec);

/// Ids as "7", "0-9", "0-9,12,20-23" (ascending ranges, no spaces needed);
/// te::Error naming the bad part otherwise. Order is kept, duplicates too.
std::vector<int> parseIdList(const std::string& spec);

/// White border around each marker, in millimetres or in marker cells (bits).
struct QuietZone {
    double value = 2;
    bool inBits = true;
};
/// "2bits", "1bit", "5mm" (a unit is required); te::Error otherwise.
QuietZone parseQuietZone(const std::string& spec);

struct SheetOptions {
    std::string family = "DICT_6X6_250"; // MarkerFamily name
    std::vector<int> ids = {0};
    double markerSide = 50; // mm, the nominal square (see MarkerFamily.hpp)
    PaperSize paper;
    bool landscape = false;
    double margin = 10;   // mm on every side of the paper, left empty
    QuietZone quietZone;  // white around each marker, inside its cut marks
    double spacing = 6;   // mm between neighbouring cut boxes
    bool cutMarks = true; // corner marks around each marker's box (need spacing >= 1 mm)
    bool labels = true;   // "id 12" under each marker
    double labelSize = 3; // mm, text height of labels and footer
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

struct BoardSheetOptions {
    SheetBoardKind kind = SheetBoardKind::Grid;
    std::string dictionary = "DICT_6X6_250"; // ArUco dictionary (grid, charuco)
    int columns = 5;        // markers (grid) or squares (charuco, chessboard) along x
    int rows = 7;           // along y
    double markerSide = 40; // mm: grid and charuco marker side
    double separation = 10; // mm: grid gap between markers
    double squareSide = 30; // mm: charuco / chessboard square side
    int firstId = 0;        // grid: id of the top-left marker
    PaperSize paper;
    bool landscape = false;
    bool autoRotate = true; // turn the page when the board fits only that way
    double margin = 10;     // mm on every side of the paper
    double quietZone = 10;  // mm of white around the board, inside the cut marks
    bool cutMarks = true;
    double labelSize = 3; // mm, caption and footer text

    /// The tracker's definition of this board (metres); grid and charuco only.
    BoardDefinition definition() const;
};

struct SheetMarker {
    int id = 0;
    cv::Rect2d box;  // the drawn pattern, mm
    cv::Mat1b cells; // 1 = black; cells.cols across box.width
};

struct SheetText {
    enum class Align { Left, Centre, Right };
    std::string text;
    cv::Point2d at;  // baseline anchor, mm
    double size = 3; // mm
    Align align = Align::Left;
    double maxWidth = 0; // mm; longer text is drawn smaller to fit (0: no limit)
};

struct SheetLine {
    cv::Point2d from, to; // mm
    double width = 0.2;   // mm
    double grey = 0.0;    // 0 black .. 1 white
};

struct SheetPage {
    std::vector<SheetMarker> markers;
    std::vector<cv::Rect2d> squares; // black chessboard squares, mm
    std::vector<SheetLine> lines;
    std::vector<SheetText> texts;
};

struct SheetLayout {
    cv::Size2d paper;      // mm as printed (landscape already applied)
    std::string paperName; // "A4 portrait"
    std::vector<SheetPage> pages;
    std::optional<BoardDefinition> board; // grid/charuco: written beside as .plf
    double markerSide = 0;                // mm, nominal marker side (0 for a chessboard)
    std::string summary;                  // one line for the log
    std::vector<std::string> hints;       // what to do next (e.g. the calibrate command)
};

SheetLayout layoutMarkerSheet(const SheetOptions& options);
SheetLayout layoutBoardSheet(const BoardSheetOptions& options);

} // namespace te
