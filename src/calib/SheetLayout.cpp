#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thirdeye/calib/SheetLayout.hpp>
#include <thirdeye/config/NumberText.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>

namespace te {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos)
        return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

// One decimal, the way a ruler is read: "50.0 mm".
std::string mm(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f mm", v);
    return buf;
}

// Rounded down to 0.1 so that the suggested size really fits.
double floorTenth(double v) {
    return std::floor(v * 10.0 + 1e-9) / 10.0;
}

bool parseNumber(const std::string& s, double& out) {
    return parseDouble(s, out);
}

bool parseInt(const std::string& s, int& out) {
    if (s.empty())
        return false;
    const char* b = s.data();
    const char* e = b + s.size();
    auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e;
}

struct Printable {
    double x, y, w, h; // mm; the area above the footer
};

double footerHeight(double labelSize) {
    return 2 * 1.4 * (0.85 * labelSize) + 6.0;
}

Printable printable(cv::Size2d paper, double margin, double labelSize) {
    return {margin, margin, paper.width - 2 * margin,
            paper.height - 2 * margin - footerHeight(labelSize) - 2.0};
}

cv::Size2d oriented(const PaperSize& p, bool landscape) {
    return landscape ? cv::Size2d(std::max(p.width, p.height), std::min(p.width, p.height))
                     : cv::Size2d(std::min(p.width, p.height), std::max(p.width, p.height));
}

std::string paperText(const PaperSize& p, cv::Size2d s) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s (%.0f x %.0f mm)", p.name.c_str(), s.width, s.height);
    return buf;
}

// The footer every page carries: what was printed, how to check its size
// (`measure` completes "measure: the bar is 100 mm, ..."), and a 100 mm
// scale bar (50 mm on narrow paper).
void addFooter(SheetPage& page, cv::Size2d paper, double margin, double labelSize,
               const std::string& what, const std::string& measure, const std::string& pageNo) {
    const double ts = 0.85 * labelSize;
    const double maxW = paper.width - 2 * margin;
    const double bottom = paper.height - margin;
    const double barLen = maxW >= 130 ? 100 : 50;
    const double barY = bottom - 1.0;
    const double x0 = margin;
    page.lines.push_back({{x0, barY}, {x0 + barLen, barY}, 0.25, 0.0});
    for (int i = 0; i <= static_cast<int>(barLen / 10); ++i) {
        const double x = x0 + 10.0 * i;
        const double tick = (i == 0 || x >= x0 + barLen - 1e-9) ? 3.0 : 1.5;
        page.lines.push_back({{x, barY}, {x, barY - tick}, 0.2, 0.0});
    }
    char bar[64];
    std::snprintf(bar, sizeof bar, "%.0f mm", barLen);
    page.texts.push_back({bar, {x0 + barLen + 2.0, barY}, ts, SheetText::Align::Left, 0});
    page.texts.push_back({"Print at actual size (100 %, no fit to page) and measure: the bar is " +
                              std::string(bar) + ", " + measure,
                          {x0, barY - 4.5},
                          ts,
                          SheetText::Align::Left,
                          maxW});
    page.texts.push_back({what,
                          {x0, barY - 4.5 - 1.4 * ts},
                          ts,
                          SheetText::Align::Left,
                          pageNo.empty() ? maxW : maxW - 15});
    if (!pageNo.empty())
        page.texts.push_back({pageNo,
                              {paper.width - margin, barY - 4.5 - 1.4 * ts},
                              ts,
                              SheetText::Align::Right,
                              0});
}

// Four L-shaped marks outside the corners of `box`, reaching at most
// `room` mm away from it, so that they stay in the gutter between boxes.
void addCutMarks(SheetPage& page, const cv::Rect2d& box, double room) {
    const double off = 0.5;
    const double len = std::min(4.0, room - off);
    if (len < 0.5)
        return;
    const double xs[2] = {box.x, box.x + box.width};
    const double ys[2] = {box.y, box.y + box.height};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            const double x = xs[i], y = ys[j];
            const double sx = i == 0 ? -1 : 1, sy = j == 0 ? -1 : 1;
            page.lines.push_back({{x + sx * off, y}, {x + sx * (off + len), y}, 0.15, 0.35});
            page.lines.push_back({{x, y + sy * off}, {x, y + sy * (off + len)}, 0.15, 0.35});
        }
}

std::string idRanges(const std::vector<int>& ids) {
    std::string out;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1)
            ++j;
        if (!out.empty())
            out += ",";
        out += std::to_string(ids[i]);
        if (j > i)
            out += "-" + std::to_string(ids[j]);
        i = j + 1;
    }
    return out;
}

} // namespace

PaperSize paperSize(const std::string& specIn) {
    const std::string spec = trim(specIn);
    struct Named {
        const char* name;
        double w, h;
    };
    static const Named named[] = {{"A3", 297, 420},
                                  {"A4", 210, 297},
                                  {"A5", 148, 210},
                                  {"Letter", 215.9, 279.4},
                                  {"Legal", 215.9, 355.6}};
    for (const auto& n : named)
        if (lower(spec) == lower(n.name))
            return {n.name, n.w, n.h};
    std::string s = lower(spec);
    if (s.size() > 2 && s.substr(s.size() - 2) == "mm")
        s = trim(s.substr(0, s.size() - 2));
    const auto x = s.find('x');
    double w = 0, h = 0;
    if (x != std::string::npos && parseNumber(trim(s.substr(0, x)), w) &&
        parseNumber(trim(s.substr(x + 1)), h)) {
        if (!(w >= 20 && h >= 20 && w <= 5000 && h <= 5000))
            throw Error("paper '" + specIn + "': width and height must be 20..5000 mm");
        char buf[64];
        std::snprintf(buf, sizeof buf, "%gx%g mm", w, h);
        return {buf, w, h};
    }
    throw Error("unknown paper size '" + specIn +
                "'; use A3, A4, A5, Letter, Legal or a custom size in millimetres such as 100x150");
}

std::vector<int> parseIdList(const std::string& spec) {
    std::vector<int> ids;
    std::stringstream ss(spec);
    std::string part;
    while (std::getline(ss, part, ',')) {
        const std::string p = trim(part);
        const auto dash = p.find('-', 1);
        int a = 0, b = 0;
        if (dash == std::string::npos) {
            if (!parseInt(p, a) || a < 0)
                throw Error("ids '" + spec + "': '" + p +
                            "' is not an id; write ids as 7, 0-9 or 0-9,12,20-23");
            ids.push_back(a);
            continue;
        }
        if (!parseInt(trim(p.substr(0, dash)), a) || !parseInt(trim(p.substr(dash + 1)), b) ||
            a < 0 || b < 0)
            throw Error("ids '" + spec + "': '" + p +
                        "' is not a range; write ids as 7, 0-9 or 0-9,12,20-23");
        if (b < a)
            throw Error("ids '" + spec + "': range '" + p + "' goes backwards; write " +
                        std::to_string(b) + "-" + std::to_string(a));
        if (b - a >= 100000)
            throw Error("ids '" + spec + "': range '" + p + "' is too long (at most 100000 ids)");
        for (int i = a; i <= b; ++i)
            ids.push_back(i);
    }
    if (ids.empty())
        throw Error("ids '" + spec + "': no ids given; write ids as 7, 0-9 or 0-9,12");
    return ids;
}

QuietZone parseQuietZone(const std::string& specIn) {
    const std::string s = lower(trim(specIn));
    auto tryUnit = [&](const char* unit, bool bits, QuietZone& q) {
        const std::string u = unit;
        if (s.size() <= u.size() || s.substr(s.size() - u.size()) != u)
            return false;
        double v = 0;
        if (!parseNumber(trim(s.substr(0, s.size() - u.size())), v))
            return false;
        q = {v, bits};
        return true;
    };
    QuietZone q;
    if (tryUnit("bits", true, q) || tryUnit("bit", true, q) || tryUnit("mm", false, q)) {
        if (q.value < 0)
            throw Error("quiet zone '" + specIn + "' must not be negative");
        return q;
    }
    throw Error("quiet zone '" + specIn +
                "': give a number with a unit, in marker cells (2bits) or millimetres (5mm)");
}

BoardDefinition BoardSheetOptions::definition() const {
    BoardDefinition d;
    d.type = kind == SheetBoardKind::Charuco ? BoardType::Charuco
             : kind == SheetBoardKind::Grid  ? BoardType::Grid
                                             : BoardType::None;
    d.dictionary = dictionary;
    d.columns = columns;
    d.rows = rows;
    d.markerSize = markerSide / 1000.0;
    d.separation = kind == SheetBoardKind::Grid ? separation / 1000.0 : 0.0;
    d.squareSize =
        kind == SheetBoardKind::Grid ? (markerSide + separation) / 1000.0 : squareSide / 1000.0;
    d.firstId = kind == SheetBoardKind::Grid ? firstId : 0;
    return d;
}

SheetLayout layoutMarkerSheet(const SheetOptions& o) {
    const MarkerFamily fam = MarkerFamily::byName(o.family);
    if (o.ids.empty())
        throw Error("no marker ids given; choose ids such as 0-9");
    for (int id : o.ids)
        if (id < 0 || id >= fam.count())
            throw Error("marker id " + std::to_string(id) + " is out of range for " + fam.name() +
                        ", which has ids 0.." + std::to_string(fam.count() - 1) +
                        "; choose ids in that range or a larger dictionary");
    if (!(o.markerSide > 0))
        throw Error("marker side must be > 0 mm");
    if (o.margin < 0)
        throw Error("margin must not be negative");
    if (o.spacing < 0)
        throw Error("spacing between markers must not be negative");
    if (!(o.labelSize > 0))
        throw Error("label size must be > 0 mm");

    const cv::Size2d paper = oriented(o.paper, o.landscape);
    const Printable area = printable(paper, o.margin, o.labelSize);
    const double n = fam.nominalCells();
    const double k = fam.cellsAcross() / n; // drawn side / nominal side
    const double qBits = o.quietZone.inBits ? o.quietZone.value / n : 0; // per mm of side
    const double qMm = o.quietZone.inBits ? 0 : o.quietZone.value;
    const double labelH = o.labels ? 1.6 * o.labelSize : 0;

    const double side = o.markerSide;
    const double drawn = side * k;
    const double quiet = qMm + qBits * side;
    const double boxW = drawn + 2 * quiet;
    const double boxH = boxW + labelH;

    if (boxW > area.w + 1e-9 || boxH > area.h + 1e-9) {
        const double maxSide =
            std::max(0.0, std::min((area.w - 2 * qMm) / (k + 2 * qBits),
                                   (area.h - labelH - 2 * qMm) / (k + 2 * qBits)));
        std::ostringstream os;
        os << "marker side " << mm(side) << " does not fit on " << paperText(o.paper, paper)
           << " with " << mm(o.margin) << " margins, a quiet zone of " << mm(quiet)
           << (o.labels ? ", the id label" : "") << " and the footer: ";
        if (maxSide >= 0.1)
            os << "the largest marker side that fits is " << mm(floorTenth(maxSide))
               << "; choose a side of at most that (--size), or a larger paper (--paper), "
                  "--landscape, smaller margins (--margin) or quiet zone (--quiet-zone)";
        else
            os << "nothing fits; use a larger paper (--paper) or smaller margins (--margin)";
        throw Error(os.str());
    }

    const int cols =
        std::max(1, static_cast<int>(std::floor((area.w + o.spacing + 1e-9) / (boxW + o.spacing))));
    const int rows =
        std::max(1, static_cast<int>(std::floor((area.h + o.spacing + 1e-9) / (boxH + o.spacing))));
    const std::size_t perPage = static_cast<std::size_t>(cols) * rows;
    const std::size_t pages = (o.ids.size() + perPage - 1) / perPage;

    SheetLayout out;
    out.paper = paper;
    out.paperName = o.paper.name + (o.landscape ? " landscape" : " portrait");
    out.markerSide = side;

    std::ostringstream what;
    what << fam.name() << " \u2014 marker side " << mm(side);
    if (fam.isAprilTag() && fam.cellsAcross() != fam.nominalCells())
        what << " (inner edge of the black ring; whole pattern " << mm(drawn) << ")";
    else
        what << " (outer edge of the black border)";
    what << " \u2014 quiet zone " << mm(quiet);
    const std::string measure = "each marker side " + mm(side) + ".";

    for (std::size_t p = 0; p < pages; ++p) {
        SheetPage page;
        const std::size_t first = p * perPage;
        const std::size_t count = std::min(perPage, o.ids.size() - first);
        const int usedCols = static_cast<int>(std::min<std::size_t>(cols, count));
        const double blockW = usedCols * boxW + (usedCols - 1) * o.spacing;
        const double x0 = area.x + (area.w - blockW) / 2;
        for (std::size_t i = 0; i < count; ++i) {
            const int c = static_cast<int>(i % cols), r = static_cast<int>(i / cols);
            const double bx = x0 + c * (boxW + o.spacing);
            const double by = area.y + r * (boxH + o.spacing);
            const int id = o.ids[first + i];
            page.markers.push_back({id, {bx + quiet, by + quiet, drawn, drawn}, fam.cells(id)});
            if (o.labels)
                page.texts.push_back({"id " + std::to_string(id),
                                      {bx + boxW / 2, by + boxW + 1.15 * o.labelSize},
                                      o.labelSize,
                                      SheetText::Align::Centre,
                                      boxW});
            if (o.cutMarks)
                addCutMarks(page, {bx, by, boxW, boxH}, o.spacing / 2);
        }
        const std::string pageNo =
            pages > 1 ? std::to_string(p + 1) + "/" + std::to_string(pages) : "";
        addFooter(page, paper, o.margin, o.labelSize, what.str(), measure, pageNo);
        out.pages.push_back(std::move(page));
    }

    std::ostringstream sum;
    sum << o.ids.size() << (o.ids.size() == 1 ? " marker" : " markers") << " of " << fam.name()
        << " (ids " << idRanges(o.ids) << "), side " << mm(side) << ", " << perPage << " per "
        << out.paperName << " page, " << pages << (pages == 1 ? " page" : " pages");
    out.summary = sum.str();
    char pw[64];
    std::snprintf(pw, sizeof pw, "%g", side / 1000.0);
    out.hints.push_back(std::string("track them with tracker.patternwidth = ") + pw +
                        " (metres) and the dictionary " + fam.name());
    return out;
}

SheetLayout layoutBoardSheet(const BoardSheetOptions& o) {
    const std::string kind = toString(o.kind);
    const int minCells = o.kind == SheetBoardKind::Grid      ? 1
                         : o.kind == SheetBoardKind::Charuco ? 2
                                                             : 3;
    if (o.columns < minCells || o.rows < minCells || o.columns > 100 || o.rows > 100)
        throw Error("a " + kind + " board needs " + std::to_string(minCells) +
                    "..100 columns and "
                    "rows (got " +
                    std::to_string(o.columns) + "x" + std::to_string(o.rows) +
                    "); change --columns/--rows");
    if (o.margin < 0)
        throw Error("margin must not be negative");
    if (o.quietZone < 0)
        throw Error("quiet zone must not be negative");
    if (!(o.labelSize > 0))
        throw Error("label size must be > 0 mm");

    cv::Ptr<cv::aruco::Board> board;
    std::optional<BoardDefinition> def;
    double patternW = 0, patternH = 0; // mm
    std::ostringstream what;
    std::vector<std::string> hints;
    if (o.kind == SheetBoardKind::Chessboard) {
        if (!(o.squareSide > 0))
            throw Error("chessboard square side must be > 0 mm (--square)");
        patternW = o.columns * o.squareSide;
        patternH = o.rows * o.squareSide;
        what << "chessboard " << o.columns << "x" << o.rows << " squares (" << o.columns - 1 << "x"
             << o.rows - 1 << " inner corners) \u2014 square " << mm(o.squareSide);
        char sq[32];
        std::snprintf(sq, sizeof sq, "%g", o.squareSide);
        hints.push_back("calibrate with: thirdeye calibrate --pattern chessboard --size " +
                        std::to_string(o.columns - 1) + "x" + std::to_string(o.rows - 1) +
                        " --square " + sq + " <photos> -o camera.yml");
    } else {
        try {
            arucoDictionaryId(o.dictionary);
        } catch (const Error& e) {
            std::string april;
            for (const auto& n : MarkerFamily::aprilTagNames())
                if (lower(n) == lower(o.dictionary))
                    april = n;
            if (!april.empty())
                throw Error("a " + kind +
                            " board needs an OpenCV ArUco dictionary, not the "
                            "AprilTag family '" +
                            april +
                            "'; use DICT_APRILTAG_16h5, "
                            "DICT_APRILTAG_25h9, DICT_APRILTAG_36h10 or DICT_APRILTAG_36h11 "
                            "(the same codes) with --dictionary");
            throw;
        }
        if (!(o.markerSide > 0))
            throw Error("marker side must be > 0 mm (--size)");
        BoardDefinition d = o.definition();
        const int available = arucoDictionary(d.dictionary)->bytesList.rows;
        if (o.kind == SheetBoardKind::Grid) {
            if (o.separation < 0)
                throw Error("marker separation must not be negative (--separation)");
            if (o.firstId < 0)
                throw Error("first id must not be negative (--first-id)");
            if (d.lastMarkerId() >= available) {
                std::ostringstream os;
                os << "a " << o.columns << "x" << o.rows << " grid board from first id "
                   << o.firstId << " needs ids " << o.firstId << ".." << d.lastMarkerId()
                   << ", but " << d.dictionary << " has ids 0.." << available - 1 << "; ";
                if (d.markerCount() <= available)
                    os << "lower the first id (--first-id) to at most "
                       << available - d.markerCount() << ", ";
                os << "use fewer columns/rows or a larger dictionary (--dictionary)";
                throw Error(os.str());
            }
            what << "grid board " << o.columns << "x" << o.rows << " \u2014 " << d.dictionary
                 << " ids " << d.firstMarkerId() << "-" << d.lastMarkerId()
                 << " \u2014 marker side " << mm(o.markerSide) << ", separation "
                 << mm(o.separation);
        } else {
            if (!(o.squareSide > 0))
                throw Error("charuco square side must be > 0 mm (--square)");
            if (o.markerSide >= o.squareSide)
                throw Error("a charuco marker (" + mm(o.markerSide) +
                            ", --size) must be smaller than its square (" + mm(o.squareSide) +
                            ", --square); about 0.5 to 0.75 of the square is usual");
            if (d.lastMarkerId() >= available)
                throw Error("a " + std::to_string(o.columns) + "x" + std::to_string(o.rows) +
                            " charuco board needs ids 0.." + std::to_string(d.lastMarkerId()) +
                            ", but " + d.dictionary + " has ids 0.." +
                            std::to_string(available - 1) +
                            "; use fewer columns/rows or a larger dictionary (--dictionary)");
            what << "charuco board " << o.columns << "x" << o.rows << " squares \u2014 "
                 << d.dictionary << " ids 0-" << d.lastMarkerId() << " \u2014 square "
                 << mm(o.squareSide) << ", marker side " << mm(o.markerSide);
            char sq[32], mk[32];
            std::snprintf(sq, sizeof sq, "%g", o.squareSide);
            std::snprintf(mk, sizeof mk, "%g", o.markerSide);
            hints.push_back("calibrate with: thirdeye calibrate --pattern charuco --size " +
                            std::to_string(o.columns) + "x" + std::to_string(o.rows) +
                            " --square " + sq + " --marker " + mk + " --dictionary " +
                            d.dictionary + " <photos> -o camera.yml");
        }
        board = makeBoard(d, "board");
        const cv::Size2d e = d.extent();
        patternW = e.width * 1000.0;
        patternH = e.height * 1000.0;
        def = d;
        hints.push_back("track it: load the .plf written beside the sheet with your "
                        "configuration (tracker.board); set the tracker's dictionary to " +
                        d.dictionary);
    }

    // Orientation: as asked, or turned when the board fits only the other way.
    bool landscape = o.landscape;
    auto fitScale = [&](bool land) {
        const cv::Size2d paper = oriented(o.paper, land);
        const Printable a = printable(paper, o.margin, o.labelSize);
        return std::min((a.w - 2 * o.quietZone) / patternW, (a.h - 2 * o.quietZone) / patternH);
    };
    if (fitScale(landscape) < 1.0 - 1e-9 && o.autoRotate && fitScale(!landscape) >= 1.0 - 1e-9)
        landscape = !landscape;
    const double scale = fitScale(landscape);
    if (scale < 1.0 - 1e-9) {
        const bool land = o.autoRotate && fitScale(!landscape) > scale ? !landscape : landscape;
        const double best = fitScale(land);
        const cv::Size2d paper = oriented(o.paper, land);
        std::ostringstream os;
        os << "the " << kind << " board (" << mm(patternW) << " x " << mm(patternH)
           << ") does not fit on " << paperText(o.paper, paper) << " with " << mm(o.margin)
           << " margins, a " << mm(o.quietZone) << " quiet zone and the footer; ";
        if (best > 0) {
            os << "at the same proportions the largest that fits has ";
            if (o.kind == SheetBoardKind::Grid)
                os << "marker side " << mm(floorTenth(o.markerSide * best)) << " and separation "
                   << mm(floorTenth(o.separation * best));
            else if (o.kind == SheetBoardKind::Charuco)
                os << "square " << mm(floorTenth(o.squareSide * best)) << " and marker side "
                   << mm(floorTenth(o.markerSide * best));
            else
                os << "square " << mm(floorTenth(o.squareSide * best));
            os << "; use those sizes, fewer columns/rows, a larger paper (--paper) or smaller "
                  "margins (--margin, --quiet-zone)";
        } else {
            os << "use a larger paper (--paper) or smaller margins (--margin)";
        }
        throw Error(os.str());
    }

    SheetLayout out;
    out.paper = oriented(o.paper, landscape);
    out.paperName = o.paper.name + (landscape ? " landscape" : " portrait");
    out.board = def;
    out.markerSide = o.kind == SheetBoardKind::Chessboard ? 0 : o.markerSide;
    out.hints = hints;
    const Printable a = printable(out.paper, o.margin, o.labelSize);
    const double X0 = a.x + (a.w - patternW) / 2;
    const double Y0 = a.y + (a.h - patternH) / 2;

    SheetPage page;
    if (o.kind == SheetBoardKind::Chessboard) {
        for (int r = 0; r < o.rows; ++r)
            for (int c = 0; c < o.columns; ++c)
                if ((r + c) % 2 == 0)
                    page.squares.push_back(
                        {X0 + c * o.squareSide, Y0 + r * o.squareSide, o.squareSide, o.squareSide});
    } else {
        // Marker positions come from OpenCV's own board object, so the sheet
        // and the detector agree on every corner. Whether the board's y axis
        // points down the page (OpenCV 4.6) or up is read off the winding of
        // the first marker's corners, which the detector reports clockwise
        // as seen on the page.
        const auto& obj = board->objPoints;
        const cv::Point3f d1 = obj[0][1] - obj[0][0], d2 = obj[0][2] - obj[0][1];
        const bool yDown = d1.x * d2.y - d1.y * d2.x > 0;
        const MarkerFamily fam = MarkerFamily::byName(def->dictionary);
        auto toPage = [&](const cv::Point3f& p) {
            const double y = yDown ? p.y * 1000.0 : patternH - p.y * 1000.0;
            return cv::Point2d(X0 + p.x * 1000.0, Y0 + y);
        };
        for (std::size_t i = 0; i < obj.size(); ++i) {
            double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
            for (const auto& c : obj[i]) {
                const cv::Point2d q = toPage(c);
                x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
                x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
            }
            page.markers.push_back(
                {board->ids[i], {x0, y0, x1 - x0, y1 - y0}, fam.cells(board->ids[i])});
        }
        if (o.kind == SheetBoardKind::Charuco) {
            // Markers sit in the white squares; the other colour is black.
            const cv::Rect2d& m0 = page.markers.front().box;
            const int c0 = static_cast<int>((m0.x + m0.width / 2 - X0) / o.squareSide);
            const int r0 = static_cast<int>((m0.y + m0.height / 2 - Y0) / o.squareSide);
            const int whiteParity = (c0 + r0) % 2;
            for (int r = 0; r < o.rows; ++r)
                for (int c = 0; c < o.columns; ++c)
                    if ((r + c) % 2 != whiteParity)
                        page.squares.push_back({X0 + c * o.squareSide, Y0 + r * o.squareSide,
                                                o.squareSide, o.squareSide});
        }
    }
    if (o.cutMarks)
        addCutMarks(
            page,
            {X0 - o.quietZone, Y0 - o.quietZone, patternW + 2 * o.quietZone,
             patternH + 2 * o.quietZone},
            std::max(0.0, std::min((a.w - patternW) / 2 + o.margin, (a.h - patternH) / 2 + 2.0) -
                              o.quietZone));
    const std::string measure = "the board " + mm(patternW) + " x " + mm(patternH) + ".";
    addFooter(page, out.paper, o.margin, o.labelSize, what.str(), measure, "");
    out.pages.push_back(std::move(page));

    std::ostringstream sum;
    sum << what.str() << "; board " << mm(patternW) << " x " << mm(patternH) << " on "
        << out.paperName;
    out.summary = sum.str();
    return out;
}

} // namespace te
