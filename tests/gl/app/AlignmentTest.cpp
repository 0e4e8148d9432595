// The AR loop's end-to-end geometry: on synthetic frames with known ground
// truth, a virtual square of the marker's size, drawn with the tracked pose
// and the app's projection, covers the printed marker in the output image to
// within 1 px at its corners.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <thirdeye/app/App.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Mesh.hpp>

using namespace te;

namespace {

class SquareApp : public App {
public:
    explicit SquareApp(float scale = 1.0f) : m_scale(scale) {}
    using App::frame;
    using App::markers;

protected:
    void initialize() override {
        const float s = static_cast<float>(config().get<double>("tracker.patternwidth")) * m_scale;
        m_square = Mesh(MeshData::plane(s, s));
        m_flat = loadShader("model.vert", "flat.frag");
    }
    void render(double) override {
        drawBackground();
        m_flat.use();
        m_flat.set("uProjection", projection());
        m_flat.set("uModel", glm::mat4(1));
        m_flat.set("uColor", glm::vec4(0, 1, 0, 1));
        for (const auto& m : markers()) {
            m_flat.set("uView", m.modelMatrix);
            m_square.draw();
        }
    }

private:
    float m_scale;
    Mesh m_square;
    Shader m_flat;
};

// Pure green is the square; the synthetic scene has none.
cv::Mat squareMask(const cv::Mat& bgr) {
    cv::Mat mask;
    cv::inRange(bgr, cv::Scalar(0, 250, 0), cv::Scalar(5, 255, 5), mask);
    return mask;
}

struct AlignmentResult {
    int corners = 0;    // corners checked
    int violations = 0; // pixel centres more than 1 px from the true edge on the wrong side
    std::string first;  // the first violation, for the message
};

// Runs 8 synthetic frames with the square `scale` times the marker's size.
AlignmentResult measure(float scale) {
    SquareApp app(scale);
    for (const char* o :
         {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
          "input.size.width=640", "input.size.height=480",
          // Random views: angles 10-60 degrees, markers 60-250 px wide.
          "input.synthetic.trajectory.mode=sweep", "input.synthetic.trajectory.widthmax=250"})
        app.addOverride(o);
    app.setup();
    AlignmentResult r;
    for (int f = 0; f < 8 && app.step(); ++f) {
        const Frame& frame = app.frame();
        const cv::Mat mask = squareMask(app.lastOutput());
        for (const MarkerTruth& truth : frame.truth->markers) {
            if (!truth.fullyVisible)
                continue;
            bool tracked = false;
            for (const auto& m : app.markers())
                tracked = tracked || m.id == truth.id;
            if (!tracked)
                continue;
            // The true square, in output pixels (render target = frame size, 1:1).
            const std::vector<cv::Point2f> quad(truth.corners.begin(), truth.corners.end());
            for (const cv::Point2f& c : quad) {
                // Every pixel centre near the corner more than 1 px inside the
                // true square must be covered, every one more than 1 px outside
                // must not: the drawn edges meet within 1 px of the corner.
                for (int dy = -6; dy <= 6; ++dy)
                    for (int dx = -6; dx <= 6; ++dx) {
                        const cv::Point2f p(std::round(c.x) + dx, std::round(c.y) + dy);
                        if (p.x < 0 || p.y < 0 || p.x >= mask.cols || p.y >= mask.rows)
                            continue;
                        const double d = cv::pointPolygonTest(quad, p, true);
                        if (std::abs(d) <= 1.0)
                            continue;
                        const bool covered = mask.at<uchar>(cvRound(p.y), cvRound(p.x)) != 0;
                        if (covered != (d > 0) && r.violations++ == 0)
                            r.first = "frame " + std::to_string(frame.index) + " marker " +
                                      std::to_string(truth.id) + " pixel (" + std::to_string(p.x) +
                                      ", " + std::to_string(p.y) + ") is " + std::to_string(d) +
                                      " px from the true edge";
                    }
                ++r.corners;
            }
        }
    }
    app.finish();
    return r;
}

} // namespace

TEST(Alignment, TheVirtualSquareCoversTheMarkerWithinOnePixelAtItsCorners) {
    const AlignmentResult r = measure(1.0f);
    EXPECT_GE(r.corners, 16) << "too few markers tracked to check";
    EXPECT_EQ(r.violations, 0) << r.first;
}

TEST(Alignment, ASquareFourPercentTooLargeIsCaught) {
    // 4 % larger: corners move 1.5-7 px outwards on these 60-250 px markers.
    const AlignmentResult r = measure(1.04f);
    EXPECT_GE(r.corners, 16);
    EXPECT_GT(r.violations, 0);
}
