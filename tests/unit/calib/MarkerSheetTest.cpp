// `thirdeye markers` sheets: generated, rasterised through the PNG writer,
// and detected again with the matching dictionary — every id, at the place
// and size requested in millimetres. Plus the PDF/SVG files and bad input.
#include "CalibTestSupport.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thirdeye/calib/SheetLayout.hpp>
#include <thirdeye/calib/SheetWriter.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>

using te::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

constexpr double kDpi = 200;
double px(double mm, double dpi = kDpi) {
    return mm / 25.4 * dpi;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no te::Error thrown)";
}

std::string readAll(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

struct Found {
    cv::Point2d centre;
    double side = 0; // mean side, px
};

std::map<int, Found> detectAruco(const cv::Mat& img, const std::string& dictionary) {
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    auto params = cv::aruco::DetectorParameters::create();
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    cv::aruco::detectMarkers(img, te::arucoDictionary(dictionary), corners, ids, params);
    std::map<int, Found> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        Found f;
        for (int k = 0; k < 4; ++k) {
            f.centre += cv::Point2d(corners[i][k]) / 4.0;
            f.side += cv::norm(corners[i][k] - corners[i][(k + 1) % 4]) / 4.0;
        }
        EXPECT_EQ(out.count(ids[i]), 0u) << "id " << ids[i] << " found twice";
        out[ids[i]] = f;
    }
    return out;
}

std::map<int, Found> detectAprilTag(const cv::Mat& bgr, apriltag_family_t* family) {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    apriltag_detector_t* det = apriltag_detector_create();
    apriltag_detector_add_family_bits(det, family, 1); // small decode table: fast setup
    det->quad_decimate = 2;
    image_u8_t im{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
    zarray_t* dets = apriltag_detector_detect(det, &im);
    std::map<int, Found> out;
    for (int i = 0; i < zarray_size(dets); ++i) {
        apriltag_detection_t* d;
        zarray_get(dets, i, &d);
        Found f{{d->c[0], d->c[1]}, 0};
        for (int k = 0; k < 4; ++k)
            f.side +=
                std::hypot(d->p[k][0] - d->p[(k + 1) % 4][0], d->p[k][1] - d->p[(k + 1) % 4][1]) /
                4.0;
        out[d->id] = f;
    }
    apriltag_detections_destroy(dets);
    apriltag_detector_destroy(det);
    return out;
}

// cairo and fontconfig keep caches for the process; free them at the end so
// LeakSanitizer sees a clean exit (the CLI does the same).
class SheetWriterCleanup : public ::testing::Environment {
public:
    void TearDown() override { te::releaseSheetWriterCaches(); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new SheetWriterCleanup);

} // namespace

// Every marker of a two-page sheet is found on its page, with the requested
// side, in reading order, at the requested pitch (marker + quiet zone +
// spacing, in mm at the PNG's dpi).
TEST(MarkerSheet, EveryArucoMarkerIsDetectedWhereAndAsLargeAsRequested) {
    ScratchDir out;
    te::SheetOptions o;
    o.family = "DICT_6X6_250";
    o.ids = te::parseIdList("0-9,12,20-23");
    o.markerSide = 30;
    o.quietZone = te::parseQuietZone("2bits");
    const te::SheetLayout sheet = te::layoutMarkerSheet(o);
    ASSERT_EQ(sheet.pages.size(), 2u);
    const auto files = te::writeSheet(sheet, out / "sheet.png", kDpi);
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0].filename(), "sheet-1.png");

    // 6x6 bits + border = 8 cells of 3.75 mm; quiet zone 2 cells each side.
    const double pitch = px(30 + 2 * 7.5 + o.spacing);
    std::vector<int> seen;
    for (std::size_t p = 0; p < files.size(); ++p) {
        const cv::Mat img = cv::imread(files[p].string());
        ASSERT_FALSE(img.empty());
        EXPECT_NEAR(img.cols, px(210), 1.0);
        EXPECT_NEAR(img.rows, px(297), 1.0);
        const auto found = detectAruco(img, "DICT_6X6_250");
        ASSERT_EQ(found.size(), sheet.pages[p].markers.size()) << "page " << p + 1;
        const Found* prev = nullptr;
        for (const auto& m : sheet.pages[p].markers) {
            ASSERT_EQ(found.count(m.id), 1u) << "id " << m.id << " not found on page " << p + 1;
            const Found& f = found.at(m.id);
            seen.push_back(m.id);
            EXPECT_NEAR(f.side, px(30), 1.0) << "id " << m.id;
            if (prev) {
                const cv::Point2d d = f.centre - prev->centre;
                if (std::abs(d.y) < 1.0) { // same row: one pitch to the right
                    EXPECT_NEAR(d.x, pitch, 1.0) << "id " << m.id;
                } else { // next row starts left, one row pitch (+ label) down
                    EXPECT_LT(d.x, 0);
                    EXPECT_NEAR(d.y, pitch + px(1.6 * o.labelSize), 1.0) << "id " << m.id;
                }
            }
            prev = &f;
        }
    }
    EXPECT_EQ(seen, o.ids);
}

// Other dictionary sizes and the AprilTag codes as OpenCV dictionaries.
TEST(MarkerSheet, OtherArucoDictionaries) {
    for (const char* dict :
         {"DICT_4X4_50", "DICT_7X7_1000", "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11"}) {
        te::SheetOptions o;
        o.family = dict;
        o.ids = {0, 3, 17, 41};
        o.markerSide = 35;
        const te::SheetLayout sheet = te::layoutMarkerSheet(o);
        const auto found = detectAruco(te::renderSheetPage(sheet, 0, kDpi), dict);
        EXPECT_EQ(found.size(), 4u) << dict;
        for (int id : o.ids)
            EXPECT_EQ(found.count(id), 1u) << dict << " id " << id;
    }
}

// AprilTag families drawn from libapriltag's codes, found by its detector;
// the detected quad is the nominal side (for tagStandard41h12 the inner edge
// of the black ring, 5 of its 9 cells).
TEST(MarkerSheet, AprilTagFamiliesAreDetectedByAprilTag) {
    struct Case {
        const char* name;
        apriltag_family_t* (*create)();
        void (*destroy)(apriltag_family_t*);
    };
    for (const Case& c :
         {Case{"tag36h11", tag36h11_create, tag36h11_destroy},
          Case{"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy}}) {
        te::SheetOptions o;
        o.family = c.name;
        o.ids = {0, 1, 586};
        o.markerSide = 40;
        const te::SheetLayout sheet = te::layoutMarkerSheet(o);
        apriltag_family_t* fam = c.create();
        std::map<int, Found> found;
        for (std::size_t p = 0; p < sheet.pages.size(); ++p)
            for (const auto& [id, f] : detectAprilTag(te::renderSheetPage(sheet, p, 100), fam))
                found[id] = f;
        c.destroy(fam);
        ASSERT_EQ(found.size(), 3u) << c.name;
        for (int id : o.ids) {
            ASSERT_EQ(found.count(id), 1u) << c.name << " id " << id;
            EXPECT_NEAR(found[id].side, px(40, 100), 1.0) << c.name << " id " << id;
        }
    }
    const te::MarkerFamily t41 = te::MarkerFamily::byName("TAGSTANDARD41H12");
    EXPECT_EQ(t41.name(), "tagStandard41h12");
    EXPECT_EQ(t41.cellsAcross(), 9);
    EXPECT_EQ(t41.nominalCells(), 5);
    EXPECT_EQ(t41.count(), 2115);
}

TEST(MarkerSheet, PdfAndSvgAreVectorAtTheRightPaperSize) {
    ScratchDir out;
    te::SheetOptions o;
    o.ids = te::parseIdList("0-13");
    o.markerSide = 40;
    const te::SheetLayout sheet = te::layoutMarkerSheet(o);
    ASSERT_GE(sheet.pages.size(), 2u);
    te::writeSheet(sheet, out / "m.pdf");
    const std::string pdf = readAll(out / "m.pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_THAT(pdf, HasSubstr("/MediaBox [ 0 0 595.27")); // 210 mm
    EXPECT_THAT(pdf, HasSubstr(" 841.88"));                // 297 mm
    EXPECT_THAT(pdf, HasSubstr("/Count " + std::to_string(sheet.pages.size())));

    te::SheetOptions l = o;
    l.paper = te::paperSize("letter");
    l.landscape = true;
    l.ids = {5};
    te::writeSheet(te::layoutMarkerSheet(l), out / "m.svg");
    const std::string svg = readAll(out / "m.svg");
    EXPECT_THAT(svg, HasSubstr("width=\"279.4mm\" height=\"215.9mm\""));
    EXPECT_THAT(svg, HasSubstr("viewBox=\"0 0 279.4 215.9\""));
    EXPECT_EQ(svg.find("<image"), std::string::npos); // no bitmap inside

    // The PNG says its resolution (pHYs, pixels per metre).
    te::writeSheet(te::layoutMarkerSheet(l), out / "m.png", 300);
    const std::string png = readAll(out / "m.png");
    ASSERT_GT(png.size(), 50u);
    EXPECT_EQ(png.substr(37, 4), "pHYs");
    const auto ppm =
        (static_cast<unsigned char>(png[41]) << 24) | (static_cast<unsigned char>(png[42]) << 16) |
        (static_cast<unsigned char>(png[43]) << 8) | static_cast<unsigned char>(png[44]);
    EXPECT_EQ(ppm, 11811u);                                     // 300 dpi
    EXPECT_FALSE(cv::imread((out / "m.png").string()).empty()); // CRC accepted by libpng
    EXPECT_EQ(te::test::fileCount(out.path()), 3);
}

TEST(MarkerSheet, FooterStatesThePrintedSize) {
    te::SheetOptions o;
    o.markerSide = 50;
    const te::SheetLayout sheet = te::layoutMarkerSheet(o);
    std::string all;
    for (const auto& t : sheet.pages[0].texts)
        all += t.text + "\n";
    EXPECT_THAT(all, HasSubstr("marker side 50.0 mm"));
    EXPECT_THAT(all, HasSubstr("Print at actual size"));
    EXPECT_THAT(all, HasSubstr("the bar is 100 mm"));
    EXPECT_THAT(all, HasSubstr("id 0"));
    // The scale bar, the longest line, is 100 mm long.
    double longest = 0;
    for (const auto& l : sheet.pages[0].lines)
        longest = std::max(longest, cv::norm(l.to - l.from));
    EXPECT_NEAR(longest, 100.0, 1e-9);
}

TEST(MarkerSheetErrors, UnknownDictionary) {
    ScratchDir out;
    te::SheetOptions o;
    o.family = "DICT_6X6_25O";
    const std::string msg =
        errorOf([&] { te::writeSheet(te::layoutMarkerSheet(o), out / "a.pdf"); });
    EXPECT_THAT(msg, HasSubstr("unknown marker dictionary 'DICT_6X6_25O'"));
    EXPECT_THAT(msg, HasSubstr("DICT_6X6_250"));
    EXPECT_THAT(msg, HasSubstr("AprilTag families: tag16h5"));
    EXPECT_FALSE(std::filesystem::exists(out / "a.pdf"));
}

TEST(MarkerSheetErrors, IdOutOfRange) {
    te::SheetOptions o;
    o.family = "DICT_4X4_50";
    o.ids = te::parseIdList("45-50");
    EXPECT_THAT(errorOf([&] { te::layoutMarkerSheet(o); }),
                HasSubstr("marker id 50 is out of range for DICT_4X4_50, which has ids 0..49"));
    o.family = "tag16h5";
    o.ids = {30};
    EXPECT_THAT(errorOf([&] { te::layoutMarkerSheet(o); }),
                HasSubstr("marker id 30 is out of range for tag16h5, which has ids 0..29"));
}

// The size the message offers fits; a little more does not.
TEST(MarkerSheetErrors, TooLargeForThePaperSaysWhatFits) {
    te::SheetOptions o;
    o.markerSide = 300;
    const std::string msg = errorOf([&] { te::layoutMarkerSheet(o); });
    EXPECT_THAT(msg, HasSubstr("marker side 300.0 mm does not fit on A4 (210 x 297 mm)"));
    const std::string key = "the largest marker side that fits is ";
    const auto at = msg.find(key);
    ASSERT_NE(at, std::string::npos) << msg;
    const double largest = std::stod(msg.substr(at + key.size()));
    o.markerSide = largest;
    EXPECT_NO_THROW(te::layoutMarkerSheet(o));
    o.markerSide = largest + 0.2;
    EXPECT_THROW(te::layoutMarkerSheet(o), te::Error);
    o.markerSide = 20;
    o.paper = te::paperSize("30x30");
    EXPECT_THAT(errorOf([&] { te::layoutMarkerSheet(o); }), HasSubstr("nothing fits"));
}

TEST(MarkerSheetErrors, BadOutputLeavesNoFile) {
    ScratchDir out;
    const te::SheetLayout sheet = te::layoutMarkerSheet({});
    EXPECT_THAT(errorOf([&] { te::writeSheet(sheet, out / "a.jpg"); }),
                HasSubstr("end the file name in .pdf, .svg or .png"));
    EXPECT_THAT(errorOf([&] { te::writeSheet(sheet, out / "nope" / "a.pdf"); }),
                HasSubstr("does not exist"));
    EXPECT_THAT(errorOf([&] { te::writeSheet(sheet, out / "a.png", 5000); }),
                HasSubstr("outside 30..1200 (--dpi)"));
    EXPECT_EQ(te::test::fileCount(out.path()), 0);
}

TEST(SheetParse, IdLists) {
    EXPECT_EQ(te::parseIdList("7"), std::vector<int>{7});
    EXPECT_EQ(te::parseIdList("0-3,12, 20-21"), (std::vector<int>{0, 1, 2, 3, 12, 20, 21}));
    EXPECT_THAT(errorOf([] { te::parseIdList("5-3"); }),
                HasSubstr("range '5-3' goes backwards; write 3-5"));
    EXPECT_THAT(errorOf([] { te::parseIdList("1,x"); }),
                HasSubstr("'x' is not an id; write ids as 7, 0-9 or 0-9,12,20-23"));
    EXPECT_THAT(errorOf([] { te::parseIdList("-4"); }), HasSubstr("is not an id"));
    EXPECT_THAT(errorOf([] { te::parseIdList(""); }), HasSubstr("no ids given"));
}

TEST(SheetParse, PaperAndQuietZone) {
    EXPECT_EQ(te::paperSize("a4").name, "A4");
    EXPECT_DOUBLE_EQ(te::paperSize("Letter").width, 215.9);
    const te::PaperSize custom = te::paperSize("100x150");
    EXPECT_DOUBLE_EQ(custom.width, 100);
    EXPECT_DOUBLE_EQ(custom.height, 150);
    EXPECT_THAT(errorOf([] { te::paperSize("B5"); }),
                HasSubstr("unknown paper size 'B5'; use A3, A4, A5, Letter, Legal or a custom"));
    const te::QuietZone bits = te::parseQuietZone("2bits");
    EXPECT_TRUE(bits.inBits);
    EXPECT_DOUBLE_EQ(bits.value, 2);
    const te::QuietZone mm = te::parseQuietZone("4.5mm");
    EXPECT_FALSE(mm.inBits);
    EXPECT_DOUBLE_EQ(mm.value, 4.5);
    EXPECT_TRUE(te::parseQuietZone("1bit").inBits);
    EXPECT_THAT(errorOf([] { te::parseQuietZone("5"); }), HasSubstr("give a number with a unit"));
}
