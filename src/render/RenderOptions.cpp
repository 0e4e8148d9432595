#include <thirdeye/render/RenderOptions.hpp>

namespace te {

void declareRenderParameters(Schema& s) {
    s.group("render", "How virtual content and the camera image are drawn");
    s.add("render.width", 0, "Render target width; 0 = the input frame's width (exact alignment)")
        .range(0, 16384)
        .unit("px");
    s.add("render.height", 0, "Render target height; 0 = the input frame's height")
        .range(0, 16384)
        .unit("px");
    s.add("render.samples", 0, "Multisample anti-aliasing samples of the render target (0 = off)")
        .range(0, 16);
    s.addList("render.clearcolor", ValueType::Float, {0.0, 0.0, 0.0},
              "Colour around the image (fit mode) and where nothing is drawn: r, g, b in 0..1")
        .range(0.0, 1.0);
    s.add("render.shaderdir", "",
          "Directory to load shaders from (files there override the embedded ones and are "
          "reloaded when they change); empty = embedded only");
    s.add("render.undistort", false,
          "Undistort the camera image with the camera model's distortion while drawing it");
    s.group("render.background", "The camera frame behind the scene");
    s.add("render.background.fit", "fit",
          "Keep the image's aspect: fit (whole image, bars), crop (fill, cut edges), stretch")
        .oneOf({"fit", "crop", "stretch"});
    s.add("render.background.path", "auto",
          "How to draw it: blit (CPU swizzle + framebuffer copy, fastest on llvmpipe), shader "
          "(fragment shader: YUV, undistortion, MSAA), auto (blit when possible)")
        .oneOf({"auto", "blit", "shader"});
    s.add("render.background.linear", true,
          "Bilinear filtering when the image is scaled (false: nearest pixel)");
    s.add("render.background.streaming", false,
          "Upload frames through pixel buffer objects (see bench/render for which is faster "
          "on your driver)");
}

RenderOptions renderOptions(const ParameterList& pl) {
    RenderOptions o;
    o.width = pl.get<int>("render.width");
    o.height = pl.get<int>("render.height");
    o.samples = pl.get<int>("render.samples");
    const auto c = pl.get<std::vector<float>>("render.clearcolor");
    for (std::size_t i = 0; i < 3 && i < c.size(); ++i)
        o.clearColor[static_cast<int>(i)] = c[i];
    o.shaderDirectory = pl.get<std::string>("render.shaderdir");
    o.undistort = pl.get<bool>("render.undistort");
    o.background.fit = fitModeFromString(pl.get<std::string>("render.background.fit"));
    o.background.path = backgroundPathFromString(pl.get<std::string>("render.background.path"));
    o.background.linear = pl.get<bool>("render.background.linear");
    o.background.streaming = pl.get<bool>("render.background.streaming");
    o.background.shaders.directory = o.shaderDirectory;
    return o;
}

} // namespace te
