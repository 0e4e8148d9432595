#include "OutputFolder.hpp"

#include <algorithm>
#include <array>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <dlfcn.h>
#include <locale>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thirdeye/calib/SheetWriter.hpp>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {
namespace {

constexpr double kMmPerInch = 25.4;
constexpr double kPtPerMm = 72.0 / kMmPerInch;

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const std::string& what) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw Error(what + ": cairo failed (" + cairo_status_to_string(status) + ")");
}

// One page in millimetre user units (the caller sets the scale).
void drawPage(cairo_t* cr, const SheetPage& page) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
    cairo_new_path(cr);
    for (const auto& r : page.squares)
        cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_fill(cr);
    for (const auto& m : page.markers) {
        // Horizontal runs of black cells, all in one path: adjacent runs
        // share exact edges and are filled together, so no hairline seams.
        const double cw = m.box.width / m.cells.cols, ch = m.box.height / m.cells.rows;
        cairo_new_path(cr);
        for (int y = 0; y < m.cells.rows; ++y)
            for (int x = 0; x < m.cells.cols;) {
                if (!m.cells(y, x)) {
                    ++x;
                    continue;
                }
                int e = x;
                while (e < m.cells.cols && m.cells(y, e))
                    ++e;
                cairo_rectangle(cr, m.box.x + x * cw, m.box.y + y * ch, (e - x) * cw, ch);
                x = e;
            }
        cairo_fill(cr);
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    for (const auto& l : page.lines) {
        cairo_set_source_rgb(cr, l.grey, l.grey, l.grey);
        cairo_set_line_width(cr, l.width);
        cairo_move_to(cr, l.from.x, l.from.y);
        cairo_line_to(cr, l.to.x, l.to.y);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (const auto& t : page.texts) {
        // The font size is the em; a capital is about 0.72 em tall.
        double size = t.size / 0.72;
        cairo_set_font_size(cr, size);
        cairo_text_extents_t ext;
        cairo_text_extents(cr, t.text.c_str(), &ext);
        if (t.maxWidth > 0 && ext.x_advance > t.maxWidth) {
            size *= t.maxWidth / ext.x_advance;
            cairo_set_font_size(cr, size);
            cairo_text_extents(cr, t.text.c_str(), &ext);
        }
        double x = t.at.x;
        if (t.align == SheetText::Align::Centre)
            x -= ext.x_advance / 2;
        if (t.align == SheetText::Align::Right)
            x -= ext.x_advance;
        cairo_move_to(cr, x, t.at.y);
        cairo_show_text(cr, t.text.c_str());
    }
}

Surface rasterPage(const SheetLayout& layout, std::size_t pageIndex, double dpi) {
    if (!(dpi >= 30 && dpi <= 1200))
        throw Error("PNG resolution " + std::to_string(dpi) + " dpi is outside 30..1200 (--dpi)");
    const int w = static_cast<int>(std::ceil(layout.paper.width / kMmPerInch * dpi));
    const int h = static_cast<int>(std::ceil(layout.paper.height / kMmPerInch * dpi));
    if (static_cast<double>(w) * h > 150e6)
        throw Error("a " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixel PNG is too large; lower the resolution (--dpi) or use PDF/SVG");
    Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
    check(cairo_surface_status(s.get()), "PNG page");
    Context cr(cairo_create(s.get()));
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_scale(cr.get(), dpi / kMmPerInch, dpi / kMmPerInch);
    drawPage(cr.get(), layout.pages.at(pageIndex));
    check(cairo_status(cr.get()), "PNG page");
    cairo_surface_flush(s.get());
    return s;
}

std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0xffffffffu) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    for (std::size_t i = 0; i < n; ++i)
        crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
    return crc;
}

void putBE(std::string& s, std::uint32_t v) {
    for (int i = 3; i >= 0; --i)
        s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// cairo writes no physical size; a pHYs chunk after IHDR tells image viewers
// and print dialogs the dpi, so "print at actual size" works for the PNG too.
std::string withPhysicalSize(std::string png, double dpi) {
    constexpr std::size_t kAfterIhdr = 8 + 25;
    if (png.size() < kAfterIhdr || png.compare(12, 4, "IHDR") != 0)
        return png;
    const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
    std::string chunk;
    putBE(chunk, 9);
    std::string body = "pHYs";
    putBE(body, ppm);
    putBE(body, ppm);
    body.push_back(1); // unit: metre
    chunk += body;
    putBE(chunk,
          crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()) ^ 0xffffffffu);
    png.insert(kAfterIhdr, chunk);
    return png;
}

std::string lowerExt(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

std::string number(double v) {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os.precision(6);
    os << v;
    return os.str();
}

} // namespace

SheetFormat sheetFormat(const std::filesystem::path& path) {
    const std::string e = lowerExt(path);
    if (e == ".pdf")
        return SheetFormat::Pdf;
    if (e == ".svg")
        return SheetFormat::Svg;
    if (e == ".png")
        return SheetFormat::Png;
    throw Error("output '" + path.string() +
                "': unknown sheet format; end the file name in .pdf, .svg or .png");
}

void releaseSheetWriterCaches() {
    cairo_debug_reset_static_data();
    // cairo's labels load fontconfig, which keeps its configuration until
    // FcFini(). ThirdEye does not link fontconfig itself, so it is looked up
    // in the process; absent, there is nothing to free.
    if (void* fini = dlsym(RTLD_DEFAULT, "FcFini"))
        reinterpret_cast<void (*)()>(fini)();
}

std::filesystem::path boardDefinitionPath(const std::filesystem::path& sheet) {
    std::filesystem::path p = sheet;
    p.replace_extension(".plf");
    return p;
}

std::vector<std::filesystem::path> sheetFiles(const SheetLayout& layout,
                                              const std::filesystem::path& path) {
    std::vector<std::filesystem::path> out;
    if (sheetFormat(path) == SheetFormat::Pdf || layout.pages.size() <= 1) {
        out.push_back(path);
    } else {
        for (std::size_t i = 0; i < layout.pages.size(); ++i) {
            std::filesystem::path p = path;
            p.replace_filename(path.stem().string() + "-" + std::to_string(i + 1) +
                               path.extension().string());
            out.push_back(p);
        }
    }
    if (layout.board)
        out.push_back(boardDefinitionPath(path));
    return out;
}

std::string boardDefinitionPlf(const BoardDefinition& b, const std::string& sheetName) {
    const bool grid = b.type == BoardType::Grid;
    std::ostringstream os;
    os << "# Board printed by `thirdeye markers` as " << sheetName << ".\n"
       << "# Load this file with your configuration so the tracker knows the board.\n"
       << "tracker = { patternwidth = " << number(b.markerSize) << ";  # marker side, metres\n"
       << "            board = { type = " << toString(b.type) << ";  # none | grid | charuco\n"
       << "                      dictionary = " << b.dictionary << ";\n"
       << "                      columns = " << b.columns
       << ";  # markers (grid) or squares (charuco) along x\n"
       << "                      rows = " << b.rows << ";     # along y\n"
       << "                      markersize = " << number(b.markerSize)
       << ";  # marker side, metres\n"
       << "                      separation = " << number(grid ? b.separation : 0.0)
       << ";  # grid only: gap between markers, metres\n"
       << "                      squaresize = " << number(b.squareSize)
       << ";  # charuco only: chessboard square side, metres\n"
       << "                      firstid = " << (grid ? b.firstId : 0)
       << ";  # grid only: id of the first marker\n"
       << "                    } }\n";
    return os.str();
}

cv::Mat renderSheetPage(const SheetLayout& layout, std::size_t page, double dpi) {
    if (page >= layout.pages.size())
        throw Error("sheet page " + std::to_string(page + 1) + " does not exist (the sheet has " +
                    std::to_string(layout.pages.size()) + ")");
    Surface s = rasterPage(layout, page, dpi);
    cv::Mat bgra(cairo_image_surface_get_height(s.get()), cairo_image_surface_get_width(s.get()),
                 CV_8UC4, cairo_image_surface_get_data(s.get()),
                 static_cast<std::size_t>(cairo_image_surface_get_stride(s.get())));
    cv::Mat bgr;
    cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR); // copies before the surface goes
    return bgr;
}

std::vector<std::filesystem::path> writeSheet(const SheetLayout& layout,
                                              const std::filesystem::path& path, double dpi) {
    const SheetFormat format = sheetFormat(path);
    requireOutputFolder(path, "output");
    if (layout.pages.empty())
        throw Error("output '" + path.string() + "': the sheet is empty");
    const std::vector<std::filesystem::path> files = sheetFiles(layout, path);
    AtomicFiles out;
    const std::string what = "output '" + path.string() + "'";

    if (format == SheetFormat::Pdf) {
        std::string bytes;
        Surface s(cairo_pdf_surface_create_for_stream(
            appendToString, &bytes, layout.paper.width * kPtPerMm, layout.paper.height * kPtPerMm));
        check(cairo_surface_status(s.get()), what);
        cairo_pdf_surface_set_metadata(s.get(), CAIRO_PDF_METADATA_TITLE, layout.summary.c_str());
        cairo_pdf_surface_set_metadata(s.get(), CAIRO_PDF_METADATA_CREATOR, "thirdeye markers");
        Context cr(cairo_create(s.get()));
        cairo_scale(cr.get(), kPtPerMm, kPtPerMm);
        for (const auto& page : layout.pages) {
            drawPage(cr.get(), page);
            cairo_show_page(cr.get());
        }
        check(cairo_status(cr.get()), what);
        cr.reset();
        cairo_surface_finish(s.get());
        check(cairo_surface_status(s.get()), what);
        out.add(files[0], std::move(bytes));
    } else {
        for (std::size_t i = 0; i < layout.pages.size(); ++i) {
            std::string bytes;
            if (format == SheetFormat::Svg) {
                // Surface units are millimetres and the document says so:
                // width="210mm" viewBox="0 0 210 297".
                Surface s(cairo_svg_surface_create_for_stream(
                    appendToString, &bytes, layout.paper.width, layout.paper.height));
                check(cairo_surface_status(s.get()), what);
                cairo_svg_surface_set_document_unit(s.get(), CAIRO_SVG_UNIT_MM);
                Context cr(cairo_create(s.get()));
                drawPage(cr.get(), layout.pages[i]);
                check(cairo_status(cr.get()), what);
                cr.reset();
                cairo_surface_finish(s.get());
                check(cairo_surface_status(s.get()), what);
            } else {
                Surface s = rasterPage(layout, i, dpi);
                check(cairo_surface_write_to_png_stream(s.get(), appendToString, &bytes), what);
                bytes = withPhysicalSize(std::move(bytes), dpi);
            }
            out.add(files[i], std::move(bytes));
        }
    }
    if (layout.board)
        out.add(files.back(), boardDefinitionPlf(*layout.board, path.filename().string()));
    out.commit();
    return files;
}

} // namespace te
