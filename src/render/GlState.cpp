#include "Gl.hpp"

#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/GlState.hpp>

namespace te::gl {

void setViewport(const Viewport& v) {
    glViewport(v.x, v.y, v.width, v.height);
}

Viewport viewport() {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, v);
    return {v[0], v[1], v[2], v[3]};
}

void clear(const glm::vec4& color, bool depth) {
    glClearColor(color.r, color.g, color.b, color.a);
    if (depth)
        glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | (depth ? GL_DEPTH_BUFFER_BIT : 0));
}

void clearDepth() {
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
}

void setDepthTest(bool on) {
    if (on)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
}

void setDepthWrite(bool on) {
    glDepthMask(on ? GL_TRUE : GL_FALSE);
}

void setColorWrite(bool on) {
    const GLboolean b = on ? GL_TRUE : GL_FALSE;
    glColorMask(b, b, b, b);
}

void setBlend(Blend mode) {
    if (mode == Blend::None) {
        glDisable(GL_BLEND);
        return;
    }
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    switch (mode) {
    case Blend::Alpha:
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case Blend::Premultiplied:
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case Blend::Additive:
        glBlendFunc(GL_ONE, GL_ONE);
        break;
    case Blend::Multiply:
        glBlendFunc(GL_DST_COLOR, GL_ZERO);
        break;
    case Blend::None:
        break;
    }
}

void setCull(Cull mode) {
    if (mode == Cull::None) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(mode == Cull::Back ? GL_BACK : GL_FRONT);
}

void finish() {
    glFinish();
}

void checkError(const std::string& where) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR)
        return;
    std::ostringstream os;
    os << where << ": OpenGL error 0x" << std::hex << e;
    while (glGetError() != GL_NO_ERROR) {
    }
    throw Error(os.str());
}

} // namespace te::gl
