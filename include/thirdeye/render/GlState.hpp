// GlState: the few pieces of fixed-function state a demo touches — viewport,
// clearing, depth test, blending, culling — as functions, so demos and
// effects never include a GL header. All act on the current context.
//
//   te::gl::setViewport(app.imageViewport());
//   te::gl::setDepthTest(true);
//   te::gl::clearDepth();
#pragma once

#include <glm/vec4.hpp>
#include <string>

namespace te {

/// A rectangle in framebuffer pixels, GL convention: origin at the bottom
/// left. x and y may be negative (an image cropped to fill the target).
struct Viewport {
    ///@{
    /// Bottom-left corner and size, pixels.
    int x = 0, y = 0, width = 0, height = 0;
    ///@}
    bool operator==(const Viewport&) const = default; ///< same rectangle
};

namespace gl {

void setViewport(const Viewport& v);
Viewport viewport();

/// Clears colour (and depth when `depth`) of the bound framebuffer.
void clear(const glm::vec4& color, bool depth = true);
void clearDepth();

void setDepthTest(bool on);
void setDepthWrite(bool on);
/// Colour writes on/off (a depth-only pass, a shadow catcher's stencil).
void setColorWrite(bool on);

enum class Blend { None, Alpha, Premultiplied, Additive, Multiply };
void setBlend(Blend mode);

enum class Cull { None, Back, Front };
void setCull(Cull mode);

/// Waits until every submitted command has run (honest timing, tests).
void finish();

/// Throws te::Error naming `where` and the GL error when glGetError reports
/// one; a debugging aid, not for the per-frame path.
void checkError(const std::string& where);

} // namespace gl
} // namespace te
