// Private: what te::App owns, behind its pimpl (App::d). One object per
// App; the member order is the destruction order that matters (the pipeline
// after the source and the tracker, so its worker is joined first).
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thirdeye/app/App.hpp>
#include <thirdeye/app/FramePipeline.hpp>
#include <thirdeye/app/Sink.hpp>
#include <vector>

namespace te {

struct App::State {
    std::vector<InputHandler*> inputHandlers; // addInputHandler(), first added first asked
    AppArguments args;
    const std::atomic<bool>* stopFlag = nullptr;
    SourceFactory sourceFactory;           // setSourceFactory(), may be empty
    BackgroundSupplier backgroundSupplier; // setBackgroundSupplier(), may be empty
    Schema schema;
    ParameterList config;
    AppOptions options;
    RenderOptions render;

    std::unique_ptr<GlContext> context;
    std::unique_ptr<FrameSource> source;
    std::unique_ptr<Tracker> tracker;
    std::unique_ptr<Framebuffer> target;
    std::unique_ptr<Background> background;
    std::vector<std::unique_ptr<Sink>> sinks;
    // After the source and the tracker: destroyed (worker joined) before them.
    std::unique_ptr<FramePipeline> pipeline;
    const FramePipeline::Item* item = nullptr; // the pipelined frame shown, if any

    Frame frame;
    const Frame* shown = &frame; // frame, or the pipeline item's frame
    const std::vector<MarkerInfo>* markers = nullptr;
    cv::Mat image; // BGR copy for drawing, valid while imageValid
    bool imageValid = false;
    cv::Mat output; // read-back of the render target
    bool outputValid = false;

    Stats stats;
    Stats::StageId input{}, conversion{}, tracking{}, upload{}, renderStage{}, readback{},
        outputStage{}, present{}, wait{};
    double insideRender = 0; // conversion + upload ms spent inside render()
    double lastUploadMs = 0; // of the last drawBackground()

    bool setUp = false, finished = false, pendingFrame = false, inputEnded = false;
    bool quit = false, paused = false;
    int seek = 0; // +1 next, -1 previous, requested by keys
    std::optional<std::filesystem::path> screenshot;
    int screenshotCount = 0;
    std::int64_t framesRendered = 0;
    double lastStep = 0, fps = 0, minInterval = 0, titleTime = 0, startTime = 0, reloadTime = 0;
};

} // namespace te
