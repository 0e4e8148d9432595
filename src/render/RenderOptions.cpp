#include <thirdeye/config/Binder.hpp>
#include <thirdeye/render/RenderOptions.hpp>

namespace te {

void describe(Binder& b, RenderOptions& o) {
    auto r = b.group("render", "How virtual content and the camera image are drawn");
    r.field("width", &o.width, "Render target width; 0 = the input frame's width (exact alignment)")
        .range(0, 16384)
        .unit("px");
    r.field("height", &o.height, "Render target height; 0 = the input frame's height")
        .range(0, 16384)
        .unit("px");
    r.field("samples", &o.samples,
            "Multisample anti-aliasing samples of the render target (0 = off)")
        .range(0, 16);
    // r, g, b of the clear colour (its alpha stays 1).
    std::vector<float> rgb{o.clearColor.r, o.clearColor.g, o.clearColor.b};
    r.field("clearcolor", &rgb,
            "Colour around the image (fit mode) and where nothing is drawn: r, g, b in 0..1")
        .range(0.0, 1.0);
    for (std::size_t i = 0; i < 3 && i < rgb.size(); ++i)
        o.clearColor[static_cast<int>(i)] = rgb[i];
    r.field("shaderdir", &o.shaderDirectory,
            "Directory to load shaders from (files there override the embedded ones and are "
            "reloaded when they change); empty = embedded only");
    r.field("undistort", &o.undistort,
            "Undistort the camera image with the camera model's distortion while drawing it");
    BackgroundOptions& bg = o.background;
    auto g = r.group("background", "The camera frame behind the scene");
    g.field("fit", &bg.fit,
            "Keep the image's aspect: fit (whole image, bars), crop (fill, cut edges), stretch");
    g.field("path", &bg.path,
            "How to draw it: blit (CPU swizzle + framebuffer copy, fastest on llvmpipe), shader "
            "(fragment shader: YUV, undistortion, MSAA), auto (blit when possible)");
    g.field("linear", &bg.linear,
            "Bilinear filtering when the image is scaled (false: nearest pixel)");
    g.field("streaming", &bg.streaming,
            "Upload frames through pixel buffer objects (see bench/render for which is faster "
            "on your driver)");
    if (b.reading())
        bg.shaders.directory = o.shaderDirectory;
}

void declareRenderParameters(Schema& s) {
    declareOptions<RenderOptions>(s);
}

RenderOptions renderOptions(const ParameterList& pl) {
    return readOptions<RenderOptions>(pl);
}

} // namespace te
