// Runs under xvfb-run (see CMakeLists.txt): opens a GLFW window, renders a
// few frames of a camera-like picture through te::Background, and checks
// that what reached the window's framebuffer is that picture, not a blank.
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/platform/GlfwWindow.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>

int main() {
    try {
        te::GlfwWindow window(
            {.width = 320, .height = 240, .title = "te_window_check", .vsync = false});
        std::cout << "window: " << window.info().platform << ", " << window.info().renderer << "\n";
        int resized = 0;
        window.setCallbacks({.resize = [&](int, int) { ++resized; }});

        cv::Mat picture(240, 320, CV_8UC3, cv::Scalar(40, 90, 200));
        cv::circle(picture, {160, 120}, 60, {255, 255, 255}, cv::FILLED);
        te::Background bg;
        bg.upload(picture, te::PixelFormat::BGR);
        te::Framebuffer target({.size = {320, 240}});
        cv::Mat image;
        for (int frame = 0; frame < 5; ++frame) {
            target.bind();
            te::gl::clear({0, 0, 0, 1});
            bg.draw(target.size());
            te::Framebuffer::bindDefault();
            const cv::Size fb = window.framebufferSize();
            te::gl::setViewport({0, 0, fb.width, fb.height});
            te::gl::clear({0, 0, 0, 1});
            target.blitTo(nullptr, {0, 0, 320, 240}, {0, 0, fb.width, fb.height});
            // Screenshot of the window: its back buffer, just before the swap.
            if (frame == 4)
                te::Framebuffer::readDefault(image, fb);
            window.swapBuffers();
            window.pollEvents();
        }
        const cv::Size fb = window.framebufferSize();
        cv::Scalar mean, stddev;
        cv::meanStdDev(image, mean, stddev);
        const cv::Vec3b centre = image.at<cv::Vec3b>(fb.height / 2, fb.width / 2);
        std::cout << "framebuffer " << fb.width << "x" << fb.height << ", mean " << mean[0] << "/"
                  << mean[1] << "/" << mean[2] << ", stddev " << stddev[0] << "\n";
        if (stddev[0] < 10 || centre != cv::Vec3b(255, 255, 255)) {
            std::cerr << "te_window_check: the window's image is blank or wrong\n";
            return 1;
        }
        std::cout << "te_window_check: ok\n";
        return 0;
    } catch (const te::Error& e) {
        std::cerr << "te_window_check: " << e.what() << "\n";
        return 1;
    }
}
