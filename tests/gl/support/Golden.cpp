#include "Golden.hpp"

#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace te::test {

ImageDiff diffImages(const cv::Mat& a, const cv::Mat& b, int largeDiff) {
    cv::Mat d;
    cv::absdiff(a, b, d);
    std::vector<cv::Mat> ch;
    cv::split(d, ch);
    cv::Mat m = ch[0];
    for (std::size_t i = 1; i < ch.size(); ++i)
        m = cv::max(m, ch[i]);
    ImageDiff r;
    r.mean = cv::mean(m)[0];
    double mx = 0;
    cv::minMaxLoc(m, nullptr, &mx);
    r.max = static_cast<int>(mx);
    r.largeFraction =
        static_cast<double>(cv::countNonZero(m > largeDiff)) / static_cast<double>(m.total());
    return r;
}

::testing::AssertionResult matchesGolden(const cv::Mat& image, const std::string& name,
                                         const GoldenTolerance& tol) {
    const std::filesystem::path golden =
        std::filesystem::path(THIRDEYE_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
    const char* update = std::getenv("THIRDEYE_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        cv::imwrite(golden.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 9});
        std::cout << "[golden] wrote " << golden << "\n";
        return ::testing::AssertionSuccess();
    }
    const cv::Mat ref = cv::imread(golden.string(), cv::IMREAD_COLOR);
    if (ref.empty())
        return ::testing::AssertionFailure()
               << "golden image " << golden << " is missing; run scripts/update-golden";
    if (ref.size() != image.size() || ref.type() != image.type())
        return ::testing::AssertionFailure()
               << "golden " << name << " is " << ref.cols << "x" << ref.rows << ", render is "
               << image.cols << "x" << image.rows;
    const ImageDiff d = diffImages(image, ref, tol.largeDiff);
    if (d.mean <= tol.meanDiff && d.largeFraction <= tol.largeFraction)
        return ::testing::AssertionSuccess();
    const auto dir = std::filesystem::path(THIRDEYE_BINARY_DIR) / "golden-failures";
    std::filesystem::create_directories(dir);
    cv::Mat diff;
    cv::absdiff(image, ref, diff);
    cv::imwrite((dir / (name + ".actual.png")).string(), image);
    cv::imwrite((dir / (name + ".diff.png")).string(), diff * 4);
    return ::testing::AssertionFailure()
           << "render differs from golden " << name << ": mean diff " << d.mean << " (limit "
           << tol.meanDiff << "), " << d.largeFraction * 100 << "% pixels off by > "
           << tol.largeDiff << " (limit " << tol.largeFraction * 100 << "%), max " << d.max
           << "; see " << dir.string() << " (scripts/update-golden regenerates on purpose)";
}

} // namespace te::test
