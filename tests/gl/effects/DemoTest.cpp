// The effects demos through the demo registry, headless on small synthetic
// frames and on the real table photo: they run, draw their effect, and the
// photo recipe of docs/effects.md puts the shadow where the pose says.
#include "GlTest.hpp"

#include <Demos.hpp>
#include <SharedData.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/app/App.hpp>

using namespace te;

namespace {

std::unique_ptr<App> demo(const std::string& name, std::vector<std::string> overrides, int frames) {
    auto app = demos::find(name).create();
    AppArguments args;
    args.configFiles = {std::filesystem::path(THIRDEYE_SOURCE_DIR) / "configs" / (name + ".plf")};
    args.overrides = std::move(overrides);
    args.overrides.push_back("app.printstats=false");
    args.frames = frames;
    args.headless = true;
    app->setArguments(args);
    return app;
}

const std::vector<std::string> kSmall = {"input.size.width=320", "input.size.height=180"};

// The GL test fixture only for its checks and LeakSanitizer's Mesa
// suppressions; each demo makes its own headless context.
class EffectsDemos : public test::GlTest {};

} // namespace

TEST_F(EffectsDemos, RunOnTheSyntheticTableAndDrawTheirEffect) {
    // Each demo runs twice, the second time with exactly one parameter
    // changed, the one that turns its effect off; the two outputs differ, so
    // the effect drew. The light demo's read-out (text that shows the
    // estimate) is off in both runs, so only the light's effect is compared.
    struct Case {
        const char* name;
        std::vector<std::string> common;
        std::string off;
    };
    const std::vector<Case> cases = {
        {"shadow", {}, "shadow.enabled=false"},
        {"refraction", {}, "refraction.index=1.0"},
        {"light", {"lightdemo.readout=false"}, "light.estimate=false"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        std::vector<std::string> on = kSmall;
        on.insert(on.end(), c.common.begin(), c.common.end());
        auto app = demo(c.name, on, 3);
        EXPECT_EQ(app->run(), 0);
        EXPECT_EQ(app->framesRendered(), 3);
        const cv::Mat out = app->lastOutput();
        ASSERT_EQ(out.size(), cv::Size(320, 180));
        std::vector<std::string> off = on;
        off.push_back(c.off);
        auto plain = demo(c.name, off, 3);
        EXPECT_EQ(plain->run(), 0);
        cv::Mat d;
        cv::absdiff(out, plain->lastOutput(), d);
        const int changed = cv::countNonZero(d.reshape(1) > 16);
        std::cout << c.name << ": " << changed << " channel values differ by more than 16\n";
        EXPECT_GT(changed, 500); // measured: shadow 2247, refraction 4372, light 2202
    }
}

TEST_F(EffectsDemos, TheTablePhotoGetsTheShadowWhereThePoseSaysItFalls) {
    TE_REQUIRE_SHARED(photo, "photos/gboriginal.png");
    TE_REQUIRE_SHARED(calibration, "calibration/opencv_tutorial_camera.yml");
    // docs/effects.md's recipe, with a cube so the test needs no model file.
    std::vector<std::string> o = {
        "input.mode=image",
        "input.imagelist=\"" + photo.string() + "\"",
        "tracker.calibrationfile=\"" + calibration.string() + "\"",
        "scene.pose.mode=corners",
        "scene.pose.corners=252, 74, 468, 116, 386, 378, 102, 303",
        "scene.pose.size=0.168, 0.238",
        "scene.everymarker=false",
        "scene.shape=cube",
        "scene.tilt=0",
        "scene.spin=0",
        "scene.companion=false",
        "scene.offset=0.0, -0.13",
        "scene.size=0.04",
        "shadow.light.direction=-1.0, 0.0, 1.0",
    };
    auto app = demo("shadow", o, 1);
    ASSERT_EQ(app->run(), 0);
    const cv::Mat out = app->lastOutput();
    const cv::Mat in = cv::imread(photo.string());
    ASSERT_EQ(out.size(), in.size());
    cv::Mat grey, greyIn;
    cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(in, greyIn, cv::COLOR_BGR2GRAY);
    // Lit from the left at 45 degrees: the 4 cm cube's shadow lies on the
    // paper right of it, 0 to 4 cm; its far corner far beyond stays untouched.
    const cv::Mat K = (cv::Mat_<double>(3, 3) << 628.158, 0, 324.099, 0, 628.156, 260.908, 0, 0, 1);
    const cv::Mat dist =
        (cv::Mat_<double>(1, 5) << 0.0995485, -0.206384, 0.00754589, 0.00336531, 0);
    std::vector<cv::Point3d> board{
        {-0.084, 0.119, 0}, {0.084, 0.119, 0}, {0.084, -0.119, 0}, {-0.084, -0.119, 0}};
    std::vector<cv::Point2d> image{{252, 74}, {468, 116}, {386, 378}, {102, 303}};
    cv::Mat rvec, tvec;
    ASSERT_TRUE(cv::solvePnP(board, image, K, dist, rvec, tvec, false, cv::SOLVEPNP_IPPE));
    auto at = [&](double x, double y) {
        std::vector<cv::Point2d> p;
        cv::projectPoints(std::vector<cv::Point3d>{{x, y, 0}}, rvec, tvec, K, dist, p);
        return cv::Point(static_cast<int>(std::lround(p[0].x)),
                         static_cast<int>(std::lround(p[0].y)));
    };
    const cv::Point shadow = at(0.035, -0.13), far = at(0.075, -0.17);
    EXPECT_LT(grey.at<uchar>(shadow), 0.75 * greyIn.at<uchar>(shadow)) << shadow;
    EXPECT_EQ(out.at<cv::Vec3b>(far), in.at<cv::Vec3b>(far)) << far;
}
