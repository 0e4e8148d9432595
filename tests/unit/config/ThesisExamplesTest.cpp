// The .plf snippets of the thesis (§5.2.3, Programs 3, 4 and 6) pasted as
// printed, and the values shown there read back.
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>

namespace {

// Program 3 (the "..." of the printout, which elides lines, left out).
constexpr const char* kProgram3 = R"(windowtitle = ThirdEye Sample Application;
screen = {
    width = 1280;
    height = 720;
    isfullscreen = false;
}
input = {
    mode = video;
    cameraindex = 0;
    size = {
        width = 1920;
        height = 1080;
    }
}
videofile = videos/video_01.mp4;
imagelist = image_01.jpg, image_02.jpg, image_fhd_03.jpg;
)";

// Program 6.
constexpr const char* kProgram6 = R"(input = {
    mode = camera;
    cameraindex = 0;
    size = {
        width = 1920;
        height = 1080;
    }
    videofile = video_fhd_01.mp4;
    imagelist = an_image.jpg, image_hd.png, image_fhd.jpg;
}
)";

// Program 5 (tracker group).
constexpr const char* kProgram5 = R"(tracker = {
    calibrationfile = camera_data.xml;
    patternwidth = 2.0;
    threshold = 158;
    borderwidth = 0.25;
}
)";

} // namespace

TEST(ThesisExamples, Program3ReadsBack) {
    const auto pl = te::ParameterList::fromString(kProgram3, "program3.plf");
    EXPECT_EQ(pl.get<std::string>("windowtitle"), "ThirdEye Sample Application");
    EXPECT_EQ(pl.get<int>("screen.width"), 1280);
    EXPECT_EQ(pl.get<int>("screen.height"), 720);
    EXPECT_FALSE(pl.get<bool>("screen.isfullscreen"));
    EXPECT_EQ(pl.get<std::string>("input.mode"), "video");
    EXPECT_EQ(pl.get<int>("input.cameraindex"), 0);
    EXPECT_EQ(pl.get<int>("input.size.width"), 1920);
    EXPECT_EQ(pl.get<int>("input.size.height"), 1080);
    EXPECT_EQ(pl.get<std::string>("videofile"), "videos/video_01.mp4");
    EXPECT_EQ(pl.get<std::vector<std::string>>("imagelist"),
              (std::vector<std::string>{"image_01.jpg", "image_02.jpg", "image_fhd_03.jpg"}));
    EXPECT_EQ(pl.keys(), (std::vector<std::string>{"windowtitle", "screen.width", "screen.height",
                                                   "screen.isfullscreen", "input.mode",
                                                   "input.cameraindex", "input.size.width",
                                                   "input.size.height", "videofile", "imagelist"}));
}

TEST(ThesisExamples, Program6ReadsBack) {
    const auto pl = te::ParameterList::fromString(kProgram6, "program6.plf");
    EXPECT_EQ(pl.get<std::string>("input.mode"), "camera");
    EXPECT_EQ(pl.get<int>("input.cameraindex"), 0);
    EXPECT_EQ(pl.get<int>("input.size.width"), 1920);
    EXPECT_EQ(pl.get<int>("input.size.height"), 1080);
    EXPECT_EQ(pl.get<std::string>("input.videofile"), "video_fhd_01.mp4");
    EXPECT_EQ(pl.get<std::vector<std::string>>("input.imagelist"),
              (std::vector<std::string>{"an_image.jpg", "image_hd.png", "image_fhd.jpg"}));
    EXPECT_TRUE(pl.isGroup("input.size"));
}

TEST(ThesisExamples, Program5ReadsBack) {
    const auto pl = te::ParameterList::fromString(kProgram5, "program5.plf");
    EXPECT_EQ(pl.get<std::string>("tracker.calibrationfile"), "camera_data.xml");
    EXPECT_DOUBLE_EQ(pl.get<double>("tracker.patternwidth"), 2.0);
    EXPECT_EQ(pl.get<int>("tracker.threshold"), 158);
    EXPECT_FLOAT_EQ(pl.get<float>("tracker.borderwidth"), 0.25f);
    EXPECT_EQ(pl.typeOf("tracker.patternwidth"), te::ValueType::Float);
}

// Program 4: the ParametersList usage, on Program 3's file.
TEST(ThesisExamples, Program4Usage) {
    auto pl = te::ParameterList::fromString(kProgram3, "config01.plf");
    const std::string title = pl.get<std::string>("windowtitle");
    EXPECT_EQ(title, "ThirdEye Sample Application");
    EXPECT_EQ(pl.get<int>("input.size.width"), 1920);
    EXPECT_FALSE(pl.has("v-sync"));
    pl.set("v-sync", true); // not in the list: added
    EXPECT_TRUE(pl.get<bool>("v-sync"));
    pl.set("screen.isfullscreen", true); // updated in place
    EXPECT_TRUE(pl.get<bool>("screen.isfullscreen"));
    EXPECT_EQ(pl.children("screen"), (std::vector<std::string>{"width", "height", "isfullscreen"}));
}

TEST(ThesisExamples, BothGroupEndingsAccepted) {
    const auto a = te::ParameterList::fromString("g = { x = 1; }\nh = { y = 2; };\n");
    EXPECT_EQ(a.get<int>("g.x"), 1);
    EXPECT_EQ(a.get<int>("h.y"), 2);
}
