// Tracks a synthetic marker image with the installed `tracking` component.
#include <iostream>
#include <opencv2/aruco.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

int main() {
    te::Schema schema;
    te::declareTrackerParameters(schema);
    const te::TrackerOptions options = te::trackerOptions(te::loadConfiguration(schema, {}, {}));
    // Marker 7 of the default dictionary, drawn on a white page.
    cv::Mat marker;
    cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250), 7, 200,
                          marker);
    cv::Mat page(400, 400, CV_8UC1, cv::Scalar(255));
    marker.copyTo(page(cv::Rect(100, 100, 200, 200)));
    te::Frame frame;
    frame.pixels = page;
    frame.format = te::PixelFormat::GRAY;
    frame.size = page.size();
    auto tracker = te::makeTracker(options, te::trackerCamera(options));
    const auto& found = tracker->findMarkers(frame);
    const bool ok = found.size() == 1 && found[0].id == 7;
    std::cout << (ok ? "tracking-consumer: found marker 7\n" : "tracking-consumer: not found\n");
    return ok ? 0 : 1;
}
