#include "GlTest.hpp"

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/ui/gl/TuningPanel.hpp>
#include <unistd.h>

using namespace te;

namespace {

class TuningPanelTest : public test::GlTest {};

} // namespace

TEST_F(TuningPanelTest, DrawsHeadlessAndItsSaveButtonWritesTheValues) {
    Schema s;
    declareEffectsParameters(s);
    ParameterList pl;
    s.applyDefaults(pl);
    ParameterPanel model(s, pl, {"shadow", "refraction", "light"});
    ASSERT_FALSE(model.set("shadow.opacity", Value(0.25)));
    const auto file = std::filesystem::temp_directory_path() /
                      ("te-tuning-" + std::to_string(::getpid()) + ".plf");
    std::filesystem::remove(file);
    TuningPanel panel(model, {.saveFile = file});
    const cv::Size size(640, 480);
    Framebuffer fb({.size = size});
    // The window shows the target at half size in its lower-left quarter.
    const cv::Size window(640, 480);
    panel.setWindowMapping(window, size, cv::Rect(0, 0, 320, 240));
    Stats stats;
    stats.add("render", 4.0);
    cv::Mat before, after;
    auto frame = [&] {
        fb.bind();
        gl::clear({0, 0, 0, 1});
        panel.draw(size, stats, 30.0);
        fb.read(after);
    };
    fb.bind();
    gl::clear({0, 0, 0, 1});
    fb.read(before);
    frame();
    // The panel is there: a good part of the target is no longer black.
    cv::Mat grey;
    cv::cvtColor(after, grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey > 20), size.area() / 20);
    // Click the Save button: target (x, y) shows at window (x / 2, 240 + y / 2).
    const cv::Rect2d b = panel.saveButton();
    ASSERT_GT(b.area(), 0);
    const double wx = (b.x + b.width / 2) / 2, wy = 240 + (b.y + b.height / 2) / 2;
    panel.mouseMove(wx, wy);
    frame();
    panel.mouseButton(MouseButton::Left, true);
    frame();
    panel.mouseButton(MouseButton::Left, false);
    frame();
    ASSERT_TRUE(std::filesystem::exists(file)) << panel.status();
    EXPECT_NE(panel.status().find("saved to"), std::string::npos) << panel.status();
    const ParameterList back = loadConfiguration(s, {file}, {});
    std::filesystem::remove(file);
    EXPECT_FLOAT_EQ(back.get<float>("shadow.opacity"), 0.25f);
    // Hidden, it draws nothing.
    panel.key(Key::Tab, KeyAction::Press, 0);
    EXPECT_FALSE(panel.visible());
    frame();
    cv::cvtColor(after, grey, cv::COLOR_BGR2GRAY);
    EXPECT_EQ(cv::countNonZero(grey > 20), 0);
}
