#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Board.hpp>

namespace te {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const BoardDefinition& d) {
    try {
        validateBoard(d);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

BoardDefinition grid() {
    BoardDefinition d;
    d.type = BoardType::Grid;
    return d;
}

BoardDefinition charuco() {
    BoardDefinition d;
    d.type = BoardType::Charuco;
    d.markerSize = 0.02;
    return d;
}

TEST(BoardTest, ReadsTheDocumentedKeys) {
    Schema s;
    declareBoardParameters(s);
    ParameterList pl = ParameterList::fromString(
        "tracker = { board = { type = charuco; dictionary = DICT_6X6_250; columns = 5; rows = 7;\n"
        "  markersize = 0.02; squaresize = 0.04; } }\n");
    s.validate(pl);
    s.applyDefaults(pl);
    const BoardDefinition d = boardDefinition(pl);
    EXPECT_EQ(d.type, BoardType::Charuco);
    EXPECT_EQ(d.columns, 5);
    EXPECT_EQ(d.rows, 7);
    EXPECT_DOUBLE_EQ(d.squareSize, 0.04);
    EXPECT_EQ(d.markerCount(), 17);
    EXPECT_EQ(d.lastMarkerId(), 16);
}

TEST(BoardTest, DefaultsAreNoBoard) {
    Schema s;
    declareBoardParameters(s);
    ParameterList pl;
    s.applyDefaults(pl);
    EXPECT_EQ(boardDefinition(pl).type, BoardType::None);
    EXPECT_EQ(makeBoard(boardDefinition(pl)), nullptr);
}

TEST(BoardTest, GridLayoutFollowsOpenCv) {
    BoardDefinition d = grid();
    d.firstId = 10;
    const auto b = makeBoard(d);
    ASSERT_TRUE(b);
    ASSERT_EQ(b->ids.size(), 35u);
    EXPECT_EQ(b->ids.front(), 10);
    EXPECT_EQ(b->ids.back(), 44);
    const cv::Size2d e = d.extent();
    EXPECT_NEAR(e.width, 5 * 0.04 + 4 * 0.01, 1e-12);
    EXPECT_NEAR(e.height, 7 * 0.04 + 6 * 0.01, 1e-12);
    // In board coordinates (centred, y up, z out) the first marker is at
    // the top left, its corners in the single-marker order.
    const cv::Matx44d T = boardFromOpenCv(d, *b);
    auto toBoard = [&](const cv::Point3f& p) {
        const cv::Vec4d q = T * cv::Vec4d(p.x, p.y, p.z, 1);
        return cv::Point3d(q[0], q[1], q[2]);
    };
    const cv::Point3d c0 = toBoard(b->objPoints[0][0]), c1 = toBoard(b->objPoints[0][1]),
                      c3 = toBoard(b->objPoints[0][3]);
    EXPECT_NEAR(c0.x, -e.width / 2, 1e-6);
    EXPECT_NEAR(c0.y, e.height / 2, 1e-6);
    EXPECT_NEAR(c1.x - c0.x, 0.04, 1e-6);  // corner 1 to the right
    EXPECT_NEAR(c3.y - c0.y, -0.04, 1e-6); // corner 3 below
    // The last marker at the bottom right.
    const cv::Point3d l2 = toBoard(b->objPoints[34][2]);
    EXPECT_NEAR(l2.x, e.width / 2, 1e-6);
    EXPECT_NEAR(l2.y, -e.height / 2, 1e-6);
    EXPECT_NEAR(cv::determinant(cv::Matx33d(T.get_minor<3, 3>(0, 0))), 1.0, 1e-12);
}

TEST(BoardTest, CharucoHasSeventeenMarkersOn5x7) {
    const auto b = makeBoard(charuco());
    ASSERT_TRUE(b);
    EXPECT_EQ(b->ids.size(), 17u);
}

TEST(BoardTest, IdsMustFitTheDictionary) {
    BoardDefinition d = grid();
    d.dictionary = "DICT_4X4_50";
    d.firstId = 20; // needs 20..54
    const std::string e = errorOf(d);
    EXPECT_THAT(e, HasSubstr("tracker.board.firstid"));
    EXPECT_THAT(e, HasSubstr("needs ids 20..54"));
    EXPECT_THAT(e, HasSubstr("DICT_4X4_50 has ids 0..49"));

    BoardDefinition c = charuco();
    c.dictionary = "DICT_4X4_50";
    c.columns = 10;
    c.rows = 11; // 55 markers
    EXPECT_THAT(errorOf(c), HasSubstr("tracker.board.dictionary"));
    EXPECT_THAT(errorOf(c), HasSubstr("needs ids 0..54"));
}

TEST(BoardTest, UnknownDictionaryListsValidNames) {
    BoardDefinition d = grid();
    d.dictionary = "DICT_9X9_50";
    const std::string e = errorOf(d);
    EXPECT_THAT(e, HasSubstr("tracker.board.dictionary"));
    EXPECT_THAT(e, HasSubstr("DICT_9X9_50"));
    EXPECT_THAT(e, HasSubstr("DICT_6X6_250"));
}

TEST(BoardTest, CharucoMarkerMustBeSmallerThanItsSquare) {
    BoardDefinition d = charuco();
    d.markerSize = 0.04;
    EXPECT_THAT(errorOf(d), HasSubstr("must be smaller than its square"));
}

TEST(BoardTest, PrefixAppearsInMessages) {
    BoardDefinition d = grid();
    d.markerSize = 0;
    try {
        validateBoard(d, "markers.board");
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(std::string(e.what()), HasSubstr("markers.board.markersize"));
    }
}

} // namespace
} // namespace te
