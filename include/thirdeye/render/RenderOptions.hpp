// RenderOptions: the `render` group of the configuration — render target
// size and multisampling, clear colour, shader directory for live editing,
// and how the camera frame is drawn (te::Background). The projection's
// near/far planes belong to the camera: tracker.near and tracker.far.
//
//   te::Schema s; te::declareRenderParameters(s);
//   te::RenderOptions o = te::renderOptions(pl);   // pl validated against s
#pragma once

#include <filesystem>
#include <glm/vec4.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/render/Background.hpp>

namespace te {

/// The render target and the background (render.*).
struct RenderOptions {
    ///@{
    /// Render target in pixels; 0 = the input frame's size.
    int width = 0, height = 0;
    ///@}
    int samples = 0;                              ///< MSAA samples of the render target (0 = off)
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f}; ///< RGBA the target is cleared to
    bool undistort = false;                  ///< undistort the camera image with the camera model
    BackgroundOptions background{};          ///< background.shaders.directory = render.shaderdir
    std::filesystem::path shaderDirectory{}; ///< empty: embedded shaders only
};

class Binder;
/// Declares or reads the `render` group (see Binder.hpp).
void describe(Binder& b, RenderOptions& options);
void declareRenderParameters(Schema& schema);
RenderOptions renderOptions(const ParameterList& pl);

} // namespace te
