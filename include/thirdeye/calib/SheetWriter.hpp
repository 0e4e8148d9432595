// SheetWriter: draws a SheetLayout with cairo as PDF, SVG or PNG — markers
// as exact filled rectangles (one path per marker, so no seams between
// cells), vector output for PDF and SVG (SVG sized in mm), PNG rasterised at
// a chosen dpi with its physical size recorded (pHYs) — and, for grid and
// ChArUco boards, the board definition (.plf) beside the sheet.
//
// A PDF holds every page; an SVG or PNG holds one, so a sheet of several
// pages becomes name-1.svg, name-2.svg, ... Everything is written to
// temporary files and renamed only when all are complete: after an error no
// output file exists.
//
//   te::SheetLayout sheet = te::layoutBoardSheet(opts);
//   for (auto& f : te::writeSheet(sheet, "board.pdf")) te::logInfo("wrote " + f.string());
//   cv::Mat page = te::renderSheetPage(sheet, 0, 200.0); // what the PNG holds, at 200 dpi
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <thirdeye/calib/SheetLayout.hpp>
#include <vector>

namespace te {

enum class SheetFormat { Pdf, Svg, Png };

/// The format for `path`'s extension (.pdf, .svg, .png, any case); te::Error
/// naming the accepted extensions otherwise.
SheetFormat sheetFormat(const std::filesystem::path& path);

/// The files writeSheet() writes for `layout` at `path`, sheet(s) first,
/// then the .plf for boards.
std::vector<std::filesystem::path> sheetFiles(const SheetLayout& layout,
                                              const std::filesystem::path& path);

/// Writes the sheet (PNG at `dpi`, 30..1200) and the board's .plf; returns
/// the files written. te::Error (and no file) on a bad path or format.
std::vector<std::filesystem::path> writeSheet(const SheetLayout& layout,
                                              const std::filesystem::path& path, double dpi = 300);

/// Page `page` rasterised at `dpi`: white paper, 8-bit BGR.
cv::Mat renderSheetPage(const SheetLayout& layout, std::size_t page, double dpi);

/// Frees the process-wide caches that cairo and fontconfig keep after the
/// first sheet (fonts, configuration), so that leak checkers see a clean
/// exit. Call it at the end of a program, when no thread draws any more.
void releaseSheetWriterCaches();

/// "board.pdf" -> "board.plf".
std::filesystem::path boardDefinitionPath(const std::filesystem::path& sheet);

/// The .plf text for `board` (the keys of Board.hpp plus tracker.patternwidth).
std::string boardDefinitionPlf(const BoardDefinition& board, const std::string& sheetName);

} // namespace te
