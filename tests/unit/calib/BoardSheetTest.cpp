// Boards from `thirdeye markers`: the sheet and its .plf are generated, the
// .plf is read back through the configuration (te::boardDefinition), and the
// rasterised sheet is tracked as a pinhole view — the pose must put the board
// at exactly the distance its printed millimetres imply: print -> track.
#include "CalibTestSupport.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/calib/SheetLayout.hpp>
#include <thirdeye/calib/SheetWriter.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#ifdef TE_HAVE_TRACKING
#include <thirdeye/tracking/TrackerOptions.hpp>
#endif

using te::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

constexpr double kDpi = 200;
constexpr double kF = 1000; // px, focal length of the virtual camera looking at the sheet

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no te::Error thrown)";
}

// A flat scan is a pinhole view of the paper from distance f / (px per metre).
cv::Matx33d sheetCamera(const cv::Mat& img) {
    return {kF, 0, (img.cols - 1) / 2.0, 0, kF, (img.rows - 1) / 2.0, 0, 0, 1};
}
double sheetDistance() {
    return kF / (kDpi / 0.0254);
}

te::BoardDefinition readPlf(const std::filesystem::path& plf) {
    const te::ParameterList pl(plf);
    EXPECT_GT(pl.get<double>("tracker.patternwidth"), 0.0);
    return te::boardDefinition(pl);
}

double rotationDeg(const cv::Vec3d& rvec) {
    return cv::norm(rvec) * 180.0 / CV_PI;
}

} // namespace

TEST(BoardSheet, GridBoardPlfAndPoseFromTheRasterisedSheet) {
    ScratchDir out;
    te::BoardSheetOptions o;
    o.kind = te::SheetBoardKind::Grid;
    o.columns = 5;
    o.rows = 7;
    o.markerSide = 25;
    o.separation = 5;
    o.firstId = 10;
    const te::SheetLayout sheet = te::layoutBoardSheet(o);
    const auto files = te::writeSheet(sheet, out / "board.png", kDpi);
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[1].filename(), "board.plf");

    const te::BoardDefinition def = readPlf(files[1]);
    EXPECT_EQ(def.type, te::BoardType::Grid);
    EXPECT_EQ(def.dictionary, "DICT_6X6_250");
    EXPECT_EQ(def.columns, 5);
    EXPECT_EQ(def.rows, 7);
    EXPECT_DOUBLE_EQ(def.markerSize, 0.025);
    EXPECT_DOUBLE_EQ(def.separation, 0.005);
    EXPECT_EQ(def.firstId, 10);
    const te::ParameterList pl(files[1]);
    EXPECT_DOUBLE_EQ(pl.get<double>("tracker.patternwidth"), 0.025);

    const cv::Mat img = cv::imread(files[0].string());
    ASSERT_FALSE(img.empty());
    const auto board = te::makeBoard(def);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    auto params = cv::aruco::DetectorParameters::create();
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    cv::aruco::detectMarkers(img, te::arucoDictionary(def.dictionary), corners, ids, params);
    ASSERT_EQ(ids.size(), 35u);
    EXPECT_EQ(*std::min_element(ids.begin(), ids.end()), 10);
    EXPECT_EQ(*std::max_element(ids.begin(), ids.end()), 44);

    const cv::Matx33d K = sheetCamera(img);
    cv::Vec3d rvec, tvec;
    const int used =
        cv::aruco::estimatePoseBoard(corners, ids, board, K, cv::noArray(), rvec, tvec);
    EXPECT_EQ(used, 35);
    EXPECT_NEAR(tvec[2], sheetDistance(), sheetDistance() * 0.003);
    EXPECT_LT(rotationDeg(rvec), 0.3);
    // Every detected corner is where the board definition puts it.
    double sq = 0;
    int n = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto it = std::find(board->ids.begin(), board->ids.end(), ids[i]);
        ASSERT_NE(it, board->ids.end());
        std::vector<cv::Point2f> proj;
        cv::projectPoints(board->objPoints[it - board->ids.begin()], rvec, tvec, K, cv::noArray(),
                          proj);
        for (int k = 0; k < 4; ++k) {
            const cv::Point2f d = proj[k] - corners[i][k];
            sq += d.dot(d);
            ++n;
        }
    }
    EXPECT_LT(std::sqrt(sq / n), 0.5);
}

// ChArUco, odd and even numbers of rows: markers must sit in the white
// squares whatever the parity, or they vanish into the black ones.
TEST(BoardSheet, CharucoBoardsAreTrackedWithTheirPlf) {
    for (const cv::Size squares : {cv::Size(5, 7), cv::Size(6, 8)}) {
        ScratchDir out;
        te::BoardSheetOptions o;
        o.kind = te::SheetBoardKind::Charuco;
        o.columns = squares.width;
        o.rows = squares.height;
        o.squareSide = 25;
        o.markerSide = 18;
        const auto files = te::writeSheet(te::layoutBoardSheet(o), out / "charuco.png", kDpi);
        ASSERT_EQ(files.size(), 2u);
        const te::BoardDefinition def = readPlf(files[1]);
        EXPECT_EQ(def.type, te::BoardType::Charuco);
        EXPECT_DOUBLE_EQ(def.squareSize, 0.025);
        EXPECT_DOUBLE_EQ(def.markerSize, 0.018);
        const auto board = std::static_pointer_cast<cv::aruco::CharucoBoard>(te::makeBoard(def));

        const cv::Mat img = cv::imread(files[0].string());
        std::vector<std::vector<cv::Point2f>> corners;
        std::vector<int> ids;
        cv::aruco::detectMarkers(img, te::arucoDictionary(def.dictionary), corners, ids);
        EXPECT_EQ(static_cast<int>(ids.size()), def.markerCount()) << squares;
        cv::Mat cc, cid;
        const cv::Ptr<cv::aruco::CharucoBoard> cb(board);
        const int n = cv::aruco::interpolateCornersCharuco(corners, ids, img, cb, cc, cid);
        ASSERT_EQ(n, (squares.width - 1) * (squares.height - 1)) << squares;
        const cv::Matx33d K = sheetCamera(img);
        cv::Vec3d rvec, tvec;
        ASSERT_TRUE(cv::aruco::estimatePoseCharucoBoard(cc, cid, cb, K, cv::noArray(), rvec, tvec));
        EXPECT_NEAR(tvec[2], sheetDistance(), sheetDistance() * 0.003) << squares;
        EXPECT_LT(rotationDeg(rvec), 0.3) << squares;
        std::vector<cv::Point3f> obj;
        for (int i = 0; i < cid.rows; ++i)
            obj.push_back(board->chessboardCorners[cid.at<int>(i)]);
        std::vector<cv::Point2f> proj;
        cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), proj);
        double sq = 0;
        for (int i = 0; i < n; ++i) {
            const cv::Point2f d = proj[i] - cc.at<cv::Point2f>(i);
            sq += d.dot(d);
        }
        EXPECT_LT(std::sqrt(sq / n), 0.3) << squares;
    }
}

// The chessboard that `thirdeye calibrate` looks for by default; it only
// fits A4 turned, which happens by itself.
TEST(BoardSheet, ChessboardForCalibration) {
    te::BoardSheetOptions o;
    o.kind = te::SheetBoardKind::Chessboard;
    o.columns = 10;
    o.rows = 7;
    o.squareSide = 20;
    const te::SheetLayout sheet = te::layoutBoardSheet(o);
    EXPECT_EQ(sheet.paperName, "A4 landscape");
    EXPECT_FALSE(sheet.board.has_value());
    EXPECT_EQ(te::sheetFiles(sheet, "chess.pdf").size(), 1u); // no .plf
    ASSERT_FALSE(sheet.hints.empty());
    EXPECT_THAT(sheet.hints[0], HasSubstr("--pattern chessboard --size 9x6 --square 20"));
    const cv::Mat img = te::renderSheetPage(sheet, 0, kDpi);
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> c;
    ASSERT_TRUE(cv::findChessboardCorners(grey, {9, 6}, c));
    EXPECT_NEAR(cv::norm(c[0] - c[1]), 20 / 25.4 * kDpi, 1.0);
}

TEST(BoardSheetErrors, IdsBeyondTheDictionary) {
    ScratchDir out;
    te::BoardSheetOptions o;
    o.columns = 5;
    o.rows = 7;
    o.firstId = 240;
    const std::string msg =
        errorOf([&] { te::writeSheet(te::layoutBoardSheet(o), out / "board.pdf"); });
    EXPECT_THAT(msg, HasSubstr("a 5x7 grid board from first id 240 needs ids 240..274, but "
                               "DICT_6X6_250 has ids 0..249"));
    EXPECT_THAT(msg, HasSubstr("lower the first id (--first-id) to at most 215"));
    o.firstId = 0;
    o.kind = te::SheetBoardKind::Charuco;
    o.dictionary = "DICT_4X4_50";
    o.columns = 12;
    o.rows = 10;
    o.squareSide = 10;
    o.markerSide = 7;
    EXPECT_THAT(errorOf([&] { te::layoutBoardSheet(o); }),
                HasSubstr("12x10 charuco board needs ids 0..59, but DICT_4X4_50 has ids 0..49"));
    EXPECT_EQ(te::test::fileCount(out.path()), 0);
}

TEST(BoardSheetErrors, TooLargeSaysTheLargestThatFits) {
    ScratchDir out;
    te::BoardSheetOptions o;
    o.kind = te::SheetBoardKind::Grid;
    o.markerSide = 40;
    o.separation = 10;
    const std::string msg =
        errorOf([&] { te::writeSheet(te::layoutBoardSheet(o), out / "board.pdf"); });
    EXPECT_THAT(msg, HasSubstr("the grid board (240.0 mm x 340.0 mm) does not fit on A4"));
    const std::string key = "the largest that fits has marker side ";
    const auto at = msg.find(key);
    ASSERT_NE(at, std::string::npos) << msg;
    const double side = std::stod(msg.substr(at + key.size()));
    const auto sep = msg.find("separation ", at);
    ASSERT_NE(sep, std::string::npos);
    const double separation = std::stod(msg.substr(sep + 11));
    EXPECT_NEAR(separation / side, 0.25, 0.01);
    o.markerSide = side;
    o.separation = separation;
    EXPECT_NO_THROW(te::layoutBoardSheet(o));
    o.markerSide = side + 0.4;
    o.separation = separation + 0.1;
    EXPECT_THROW(te::layoutBoardSheet(o), te::Error);
    EXPECT_FALSE(std::filesystem::exists(out / "board.pdf"));
    EXPECT_FALSE(std::filesystem::exists(out / "board.plf"));
}

TEST(BoardSheetErrors, WrongDictionaryKindAndSizes) {
    te::BoardSheetOptions o;
    o.dictionary = "tag36h11";
    EXPECT_THAT(errorOf([&] { te::layoutBoardSheet(o); }),
                HasSubstr("needs an OpenCV ArUco dictionary, not the AprilTag family 'tag36h11'; "
                          "use DICT_APRILTAG_16h5"));
    o.dictionary = "DICT_5X5_5";
    EXPECT_THAT(errorOf([&] { te::layoutBoardSheet(o); }),
                HasSubstr("unknown ArUco dictionary 'DICT_5X5_5'"));
    o.dictionary = "DICT_6X6_250";
    o.kind = te::SheetBoardKind::Charuco;
    o.squareSide = 20;
    o.markerSide = 20;
    EXPECT_THAT(errorOf([&] { te::layoutBoardSheet(o); }),
                HasSubstr("must be smaller than its square (20.0 mm, --square)"));
}

#ifdef TE_HAVE_TRACKING
// The .plf is a valid tracker configuration: the tracker's own schema
// accepts every key and its options carry the printed board.
TEST(BoardSheet, PlfIsReadByTheTrackerOptions) {
    ScratchDir out;
    te::BoardSheetOptions o;
    o.kind = te::SheetBoardKind::Charuco;
    o.squareSide = 30;
    o.markerSide = 15;
    const auto files = te::writeSheet(te::layoutBoardSheet(o), out / "charuco.svg");
    te::Schema schema;
    te::declareTrackerParameters(schema);
    const te::ParameterList pl = te::loadConfiguration(schema, {files.back()}, {});
    const te::TrackerOptions t = te::trackerOptions(pl);
    EXPECT_DOUBLE_EQ(t.patternWidth, 0.015);
    EXPECT_EQ(t.board.type, te::BoardType::Charuco);
    EXPECT_EQ(t.board.columns, 5);
    EXPECT_EQ(t.board.rows, 7);
    EXPECT_DOUBLE_EQ(t.board.squareSize, 0.03);
    EXPECT_DOUBLE_EQ(t.board.markerSize, 0.015);
}
#endif

TEST(BoardSheet, PlfTextHasTheDocumentedKeys) {
    te::BoardDefinition d;
    d.type = te::BoardType::Grid;
    d.markerSize = 0.04;
    d.separation = 0.01;
    const std::string plf = te::boardDefinitionPlf(d, "board.pdf");
    for (const char* key :
         {"tracker = { patternwidth = 0.04;", "board = { type = grid;",
          "dictionary = DICT_6X6_250;", "columns = 5;", "rows = 7;", "markersize = 0.04;",
          "separation = 0.01;", "squaresize = ", "firstid = 0;"})
        EXPECT_THAT(plf, HasSubstr(key));
    const te::ParameterList pl = te::ParameterList::fromString(plf, "board.plf");
    const te::BoardDefinition back = te::boardDefinition(pl);
    EXPECT_EQ(back.type, te::BoardType::Grid);
    EXPECT_DOUBLE_EQ(back.separation, 0.01);
}
