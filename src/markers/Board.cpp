#include <sstream>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te {

int BoardDefinition::markerCount() const {
    switch (type) {
    case BoardType::None:
        return 0;
    case BoardType::Grid:
        return columns * rows;
    // OpenCV 4.6 puts a marker in every square where (x % 2) != (y % 2),
    // counting y from the bottom row: floor(columns * rows / 2) of them.
    case BoardType::Charuco:
        return columns * rows / 2;
    }
    return 0;
}

cv::Size2d BoardDefinition::extent() const {
    switch (type) {
    case BoardType::None:
        return {0, 0};
    case BoardType::Grid:
        return {columns * markerSize + (columns - 1) * separation,
                rows * markerSize + (rows - 1) * separation};
    case BoardType::Charuco:
        return {columns * squareSize, rows * squareSize};
    }
    return {0, 0};
}

cv::Matx44d boardFromOpenCv(const BoardDefinition& def, const cv::aruco::Board& board) {
    const cv::Size2d e = def.extent();
    const double w = e.width / 2, h = e.height / 2;
    // Both OpenCV layouts put the pattern in [0, width] x [0, height]; 4.6
    // counts y downwards from the top (its first marker's corner 3 lies
    // below corner 0), older versions upwards from the bottom.
    const bool yDown = !board.objPoints.empty() && board.objPoints[0].size() == 4 &&
                       board.objPoints[0][3].y > board.objPoints[0][0].y;
    if (yDown)
        return {1, 0, 0, -w, 0, -1, 0, h, 0, 0, -1, 0, 0, 0, 0, 1};
    return {1, 0, 0, -w, 0, 1, 0, -h, 0, 0, 1, 0, 0, 0, 0, 1};
}

void describe(Binder& b, BoardDefinition& d) {
    b.document("A board of markers with one pose (ArUco grid or ChArUco); `thirdeye markers` "
               "writes these keys beside the sheet it prints");
    b.field("type", &d.type, "Board kind: none, an ArUco grid board, or a ChArUco board");
    b.field("dictionary", &d.dictionary,
            "Dictionary of the board's markers (must be the tracker's dictionary)")
        .oneOf(arucoDictionaryNames());
    b.field("columns", &d.columns, "Markers (grid) or chessboard squares (charuco) along x")
        .range(1, 100);
    b.field("rows", &d.rows, "Markers (grid) or chessboard squares (charuco) along y")
        .range(1, 100);
    b.field("markersize", &d.markerSize, "Side of one marker's black square")
        .range(1e-6, 1e6)
        .unit("m");
    b.field("separation", &d.separation, "Grid only: gap between neighbouring markers")
        .range(0, 1e6)
        .unit("m");
    b.field("squaresize", &d.squareSize, "ChArUco only: side of one chessboard square")
        .range(1e-6, 1e6)
        .unit("m");
    b.field("firstid", &d.firstId, "Grid only: id of the top-left marker; ids grow along each row")
        .range(0, 1e6);
    if (b.reading())
        validateBoard(d, b.prefix());
}

void declareBoardParameters(Schema& s, const std::string& p) {
    BoardDefinition d;
    Binder b = Binder::declaring(s).scope(p);
    describe(b, d);
}

BoardDefinition boardDefinition(const ParameterList& pl, const std::string& p) {
    BoardDefinition d;
    Binder b = Binder::reading(pl).scope(p);
    describe(b, d);
    return d;
}

void validateBoard(const BoardDefinition& d, const std::string& p) {
    if (d.type == BoardType::None)
        return;
    cv::Ptr<cv::aruco::Dictionary> dict;
    try {
        dict = arucoDictionary(d.dictionary);
    } catch (const Error& e) {
        throw Error(p + ".dictionary: " + e.what());
    }
    if (d.columns < 1 || d.rows < 1)
        throw Error(p + ".columns/" + p + ".rows: a board needs at least one column and row (got " +
                    std::to_string(d.columns) + "x" + std::to_string(d.rows) + ")");
    if (!(d.markerSize > 0))
        throw Error(p + ".markersize: must be > 0");
    if (d.type == BoardType::Grid) {
        if (d.separation < 0)
            throw Error(p + ".separation: must be >= 0");
        if (d.firstId < 0)
            throw Error(p + ".firstid: must be >= 0");
    } else {
        if (d.columns < 2 || d.rows < 2)
            throw Error(p + ".columns/" + p +
                        ".rows: a charuco board needs at least 2x2 squares (got " +
                        std::to_string(d.columns) + "x" + std::to_string(d.rows) + ")");
        if (!(d.squareSize > 0))
            throw Error(p + ".squaresize: must be > 0");
        if (d.markerSize >= d.squareSize) {
            std::ostringstream os;
            os << p << ".markersize: a charuco marker (" << d.markerSize
               << ") must be smaller than its square (" << p << ".squaresize = " << d.squareSize
               << ")";
            throw Error(os.str());
        }
    }
    const int available = dict->bytesList.rows;
    if (d.lastMarkerId() >= available) {
        std::ostringstream os;
        if (d.type == BoardType::Grid) {
            os << p << ".firstid: a " << d.columns << "x" << d.rows
               << " grid board starting at firstid " << d.firstId << " needs ids " << d.firstId
               << ".." << d.lastMarkerId() << ", but " << d.dictionary << " has ids 0.."
               << available - 1 << "; lower " << p << ".firstid, use fewer " << p << ".columns/"
               << p << ".rows, or choose a larger " << p << ".dictionary";
        } else {
            os << p << ".dictionary: a " << d.columns << "x" << d.rows
               << " charuco board needs ids 0.." << d.lastMarkerId() << ", but " << d.dictionary
               << " has ids 0.." << available - 1 << "; use fewer " << p << ".columns/" << p
               << ".rows or a larger dictionary";
        }
        throw Error(os.str());
    }
}

cv::Ptr<cv::aruco::Board> makeBoard(const BoardDefinition& d, const std::string& p) {
    validateBoard(d, p);
    if (d.type == BoardType::None)
        return nullptr;
    const auto dict = arucoDictionary(d.dictionary);
    if (d.type == BoardType::Grid)
        return cv::aruco::GridBoard::create(d.columns, d.rows, static_cast<float>(d.markerSize),
                                            static_cast<float>(d.separation), dict, d.firstId);
    return cv::aruco::CharucoBoard::create(d.columns, d.rows, static_cast<float>(d.squareSize),
                                           static_cast<float>(d.markerSize), dict);
}

} // namespace te
