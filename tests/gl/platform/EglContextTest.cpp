#include <gmock/gmock.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/platform/GlContext.hpp>

using namespace te;
using ::testing::HasSubstr;

TEST(EglContext, HeadlessContextReportsAnOpenGl33CoreDriver) {
    EglContext gl;
    EXPECT_FALSE(gl.isWindow());
    EXPECT_FALSE(gl.info().renderer.empty());
    EXPECT_THAT(gl.info().platform, HasSubstr("EGL"));
    const int major = std::stoi(gl.info().version);
    EXPECT_GE(major, 3);
    // A second context on the same display works and outlives the first.
    auto second = std::make_unique<EglContext>();
    second->makeCurrent();
    second.reset();
    gl.makeCurrent();
}

TEST(EglContext, AMissingDeviceIsAClearError) {
    try {
        EglContext gl({.platform = EglPlatform::Device, .device = 99});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("headless OpenGL: no usable EGL display"));
        EXPECT_THAT(e.what(), HasSubstr("screen.egl.platform = device"));
        EXPECT_THAT(e.what(), HasSubstr("no EGL device 99"));
    }
}

TEST(GlContext, ModeNamesAndWindowWithoutDisplay) {
    EXPECT_EQ(contextModeFromString("Headless"), ContextMode::Headless);
    EXPECT_THROW(contextModeFromString("offscreen"), Error);
    EXPECT_EQ(eglPlatformFromString("surfaceless"), EglPlatform::Surfaceless);
    if (!displayAvailable()) {
        try {
            createGlContext({.mode = ContextMode::Window});
            FAIL() << "no error";
        } catch (const Error& e) {
            EXPECT_THAT(e.what(), HasSubstr("no display"));
            EXPECT_THAT(e.what(), HasSubstr("screen.mode = headless"));
        }
    }
}
