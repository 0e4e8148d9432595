// thirdeye markers: printable marker sheets and boards as PDF, SVG or PNG
// (library: calib/SheetLayout.hpp, calib/SheetWriter.hpp).
//   thirdeye markers --dictionary DICT_6X6_250 --ids 0-9,12 --size 50 -o markers.pdf
//   thirdeye markers --family tag36h11 --ids 0-3 --size 80 --paper Letter -o tags.svg
//   thirdeye markers --board grid --columns 5 --rows 7 --size 25 --separation 5 -o board.pdf
//   thirdeye markers --board charuco --square 30 --size 15 -o charuco.pdf  (+ charuco.plf)
#include "Command.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thirdeye/calib/SheetLayout.hpp>
#include <thirdeye/calib/SheetWriter.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>

namespace te::cli {
namespace {

// A length in mm that must be a finite number > 0 (CLI::PositiveNumber lets
// "nan" through).
const CLI::Validator kPositiveMm(
    [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0)
            return "must be a length in mm greater than 0, got '" + text + "'";
        return {};
    },
    "MM>0");

struct MarkersArgs {
    std::string output;
    std::string dictionary = "DICT_6X6_250";
    std::string ids = "0";
    double size = 0; // mm; default by kind
    std::string board;
    int columns = 0, rows = 0; // default by kind
    double separation = 5, square = 0;
    int firstId = 0;
    std::string paper = "A4";
    bool landscape = false;
    double margin = 10, spacing = 6, labelSize = 3, dpi = 300;
    std::string quietZone; // default by kind
    bool noCutMarks = false, noLabels = false;
};

} // namespace

Command addMarkersCommand(CLI::App& app) {
    auto a = std::make_shared<MarkersArgs>();
    CLI::App* cmd = app.add_subcommand(
        "markers", "Print markers: a sheet of single markers, or a grid / ChArUco board (with its "
                   ".plf board definition) or a chessboard, as PDF, SVG or PNG");
    cmd->add_option("-o,--output", a->output, "Sheet to write: .pdf, .svg or .png")->required();
    cmd->add_option("-d,--dictionary,--family", a->dictionary,
                    "ArUco dictionary (DICT_4X4_50 ... DICT_APRILTAG_36h11) or AprilTag family "
                    "(tag16h5, tag25h9, tag36h10, tag36h11, tagStandard41h12, tagStandard52h13)")
        ->capture_default_str();
    cmd->add_option("--ids", a->ids, "Marker ids: 7, 0-9 or 0-9,12,20-23")->capture_default_str();
    cmd->add_option("--size", a->size,
                    "Marker side in mm: the outer edge of the black border (default 50 on a sheet, "
                    "25 on a grid board, 15 on a ChArUco board)")
        ->check(kPositiveMm);
    cmd->add_option("--board", a->board, "Print a board instead: grid, charuco or chessboard")
        ->check(CLI::IsMember({"grid", "charuco", "chessboard"}));
    cmd->add_option("--columns", a->columns,
                    "Board: markers (grid) or squares (charuco, chessboard) along x (default 5; "
                    "chessboard 10)");
    cmd->add_option("--rows", a->rows, "Board: along y (default 7)");
    cmd->add_option("--separation", a->separation, "Grid board: gap between markers, mm")
        ->capture_default_str();
    cmd->add_option("--square", a->square, "ChArUco / chessboard square side, mm (default 30 / 20)")
        ->check(kPositiveMm);
    cmd->add_option("--first-id", a->firstId, "Grid board: id of the top-left marker")
        ->capture_default_str();
    cmd->add_option("--paper", a->paper, "A3, A4, A5, Letter, Legal or WxH in mm")
        ->capture_default_str();
    cmd->add_flag("--landscape", a->landscape, "Turn the paper");
    cmd->add_option("--margin", a->margin, "Blank paper border, mm")->capture_default_str();
    cmd->add_option("--quiet-zone", a->quietZone,
                    "White around each marker (default 2bits) or board (default 10mm): 2bits, 5mm");
    cmd->add_option("--spacing", a->spacing, "Sheet: gap between markers' cut boxes, mm")
        ->capture_default_str();
    cmd->add_flag("--no-cut-marks", a->noCutMarks, "Leave out the cut marks");
    cmd->add_flag("--no-labels", a->noLabels, "Leave out the id under each marker");
    cmd->add_option("--label-size", a->labelSize, "Text height, mm")
        ->capture_default_str()
        ->check(kPositiveMm);
    cmd->add_option("--dpi", a->dpi, "PNG resolution")->capture_default_str();

    return {
        cmd, [a]() -> int {
            SheetLayout sheet;
            if (a->board.empty()) {
                SheetOptions o;
                o.family = a->dictionary;
                o.ids = parseIdList(a->ids);
                o.markerSide = a->size > 0 ? a->size : 50;
                if (a->size < 0)
                    throw Error("--size must be > 0 mm");
                o.paper = paperSize(a->paper);
                o.landscape = a->landscape;
                o.margin = a->margin;
                o.quietZone = parseQuietZone(a->quietZone.empty() ? "2bits" : a->quietZone);
                o.spacing = a->spacing;
                o.cutMarks = !a->noCutMarks;
                o.labels = !a->noLabels;
                o.labelSize = a->labelSize;
                sheet = layoutMarkerSheet(o);
            } else {
                BoardSheetOptions o;
                o.kind = a->board == "grid"      ? SheetBoardKind::Grid
                         : a->board == "charuco" ? SheetBoardKind::Charuco
                                                 : SheetBoardKind::Chessboard;
                const bool chess = o.kind == SheetBoardKind::Chessboard;
                o.dictionary = a->dictionary;
                o.columns = a->columns > 0 ? a->columns : chess ? 10 : 5;
                o.rows = a->rows > 0 ? a->rows : 7;
                o.markerSide = a->size > 0 ? a->size : o.kind == SheetBoardKind::Grid ? 25.0 : 15.0;
                o.separation = a->separation;
                o.squareSide = a->square > 0 ? a->square : chess ? 20.0 : 30.0;
                o.firstId = a->firstId;
                o.paper = paperSize(a->paper);
                o.landscape = a->landscape;
                o.margin = a->margin;
                o.cutMarks = !a->noCutMarks;
                o.labelSize = a->labelSize;
                const QuietZone q = parseQuietZone(a->quietZone.empty() ? "10mm" : a->quietZone);
                if (q.inBits && chess)
                    throw Error("--quiet-zone: a chessboard has no marker bits; give it in mm "
                                "(e.g. 10mm)");
                o.quietZone = q.inBits ? q.value * o.markerSide /
                                             MarkerFamily::byName(o.dictionary).nominalCells()
                                       : q.value;
                sheet = layoutBoardSheet(o);
            }
            const auto files = writeSheet(sheet, a->output, a->dpi);
            logInfo("markers: " + sheet.summary);
            for (const auto& f : files)
                std::cout << "wrote " << f.string() << '\n';
            for (const auto& h : sheet.hints)
                std::cout << h << '\n';
            return 0;
        }};
}

} // namespace te::cli
