#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/threading.h>
#include <string>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/platform/WebCamera.hpp>

// The JavaScript side (camera.js, linked with --js-library): the page's
// camera object Module.teCamera, made by web/thirdeye.js.
extern "C" {
/// 1 when the page has a playing camera; else writes why into `why`.
int te_camera_ready(char* why, int whyBytes);
/// 1 when the video shows a frame not taken yet (and marks it taken).
int te_camera_poll();
/// Uploads the current video frame into GL texture `texture` (bound to
/// TEXTURE_2D, rows flipped bottom-up) and writes its size; 0 on failure.
int te_camera_upload(unsigned texture, int* width, int* height);
/// 1 once the camera's track has ended.
int te_camera_ended();
}

namespace te {

namespace {

constexpr const char* kVertex = R"(#version 300 es
// A full-screen triangle; uv (0,0) at the bottom-left of the target.
out vec2 uv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";

// Target row 0 (the first row glReadPixels returns) must be the top of the
// picture, which the bottom-up texture holds at v = 1: sample flipped.
constexpr const char* kFragment = R"(#version 300 es
precision mediump float;
uniform sampler2D uVideo;
in vec2 uv;
out vec4 grey;
void main() {
    vec3 c = texture(uVideo, vec2(uv.x, 1.0 - uv.y)).rgb;
    grey = vec4(dot(c, vec3(0.299, 0.587, 0.114)), 0.0, 0.0, 1.0); // BT.601 luma, as cvtColor
})";

GLuint compile(GLenum type, const char* source) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw Error(std::string("camera: the grey shader did not compile: ") + log);
    }
    return s;
}

// GL state capture() changes, put back as it was: it runs between the
// app's frames, which must not notice it.
struct SavedState {
    GLint fbo = 0, readFbo = 0, program = 0, vao = 0, texture = 0, active = 0;
    GLint viewport[4] = {};
    GLint packAlign = 4, packRow = 0, unpackAlign = 4, unpackRow = 0;
    GLboolean depth = GL_FALSE, blend = GL_FALSE, scissor = GL_FALSE, cull = GL_FALSE;
    SavedState() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_PACK_ALIGNMENT, &packAlign);
        glGetIntegerv(GL_PACK_ROW_LENGTH, &packRow);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpackAlign);
        glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpackRow);
        depth = glIsEnabled(GL_DEPTH_TEST);
        blend = glIsEnabled(GL_BLEND);
        scissor = glIsEnabled(GL_SCISSOR_TEST);
        cull = glIsEnabled(GL_CULL_FACE);
    }
    ~SavedState() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(fbo));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFbo));
        glUseProgram(static_cast<GLuint>(program));
        glBindVertexArray(static_cast<GLuint>(vao));
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
        glActiveTexture(static_cast<GLenum>(active));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        glPixelStorei(GL_PACK_ALIGNMENT, packAlign);
        glPixelStorei(GL_PACK_ROW_LENGTH, packRow);
        glPixelStorei(GL_UNPACK_ALIGNMENT, unpackAlign);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, unpackRow);
        auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
        set(GL_DEPTH_TEST, depth);
        set(GL_BLEND, blend);
        set(GL_SCISSOR_TEST, scissor);
        set(GL_CULL_FACE, cull);
    }
};

} // namespace

struct WebCameraSource::Gl {
    GLuint program = 0, vao = 0, fbo = 0, grey = 0;
    GLuint colour[kTextures] = {};
    cv::Size greySize;

    Gl() {
        const GLuint vs = compile(GL_VERTEX_SHADER, kVertex);
        const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment);
        program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        GLint ok = 0;
        glGetProgramiv(program, GL_LINK_STATUS, &ok);
        if (!ok)
            throw Error("camera: the grey shader did not link");
        glUseProgram(program);
        glUniform1i(glGetUniformLocation(program, "uVideo"), 0);
        glGenVertexArrays(1, &vao);
        glGenFramebuffers(1, &fbo);
        glGenTextures(1, &grey);
        glGenTextures(kTextures, colour);
        for (GLuint t : colour) {
            glBindTexture(GL_TEXTURE_2D, t);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
    }
    ~Gl() {
        glDeleteProgram(program);
        glDeleteVertexArrays(1, &vao);
        glDeleteFramebuffers(1, &fbo);
        glDeleteTextures(1, &grey);
        glDeleteTextures(kTextures, colour);
    }
    // The R8 target, reallocated when the video's size changes (rotation).
    void sizeGrey(cv::Size size) {
        if (size == greySize)
            return;
        glBindTexture(GL_TEXTURE_2D, grey);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, size.width, size.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                     nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, grey, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error("camera: this browser cannot render into an R8 texture (" +
                        std::to_string(size.width) + "x" + std::to_string(size.height) + ")");
        greySize = size;
    }
};

WebCameraSource::WebCameraSource(WebCameraOptions options) : m_options(std::move(options)) {
    char why[512] = {};
    if (!te_camera_ready(why, sizeof why))
        throw Error(m_options.name + ": " + why);
    SavedState keep;
    m_gl = std::make_unique<Gl>();
    m_textureFrame.fill(-1);
}

WebCameraSource::~WebCameraSource() {
    m_mailbox.close();
}

SourceInfo WebCameraSource::info() const {
    SourceInfo i;
    i.mode = "camera";
    i.name = m_options.name;
    i.size = m_size;
    i.fps = m_options.fps;
    i.live = true;
    return i;
}

bool WebCameraSource::capture() {
    // The first frame is taken whatever the poll says: the page starts the
    // program once the video plays, and setup() needs a frame at once.
    if (!te_camera_poll() && m_captured > 0)
        return false;
    const double t0 = nowSeconds();
    SavedState keep;
    const int slot = static_cast<int>(m_captured % kTextures);
    int w = 0, h = 0;
    glActiveTexture(GL_TEXTURE0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    const double j0 = nowSeconds();
    const int ok = te_camera_upload(m_gl->colour[slot], &w, &h);
    m_jsMs = (nowSeconds() - j0) * 1e3;
    if (!ok || w <= 0 || h <= 0)
        return false;
    const cv::Size size(w, h);
    m_gl->sizeGrey(size);

    glBindFramebuffer(GL_FRAMEBUFFER, m_gl->fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(m_gl->program);
    glBindVertexArray(m_gl->vao);
    glBindTexture(GL_TEXTURE_2D, m_gl->colour[slot]);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    // The tracker's frame: one byte per pixel, rows top-down.
    if (!ownsPixelsExclusively(m_work) || m_work.pixels.size() != size ||
        m_work.pixels.type() != CV_8UC1)
        m_work.pixels.create(size, CV_8UC1);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_gl->fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(m_work.pixels.step[0]));
    glReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, m_work.pixels.data);

    const double now = nowSeconds();
    if (m_start < 0)
        m_start = now;
    m_work.format = PixelFormat::GRAY;
    m_work.size = size;
    m_work.index = m_captured;
    m_work.timestamp = now - m_start;
    m_work.truth.reset();
    m_textureFrame[static_cast<std::size_t>(slot)] = m_captured;
    m_textureSize[static_cast<std::size_t>(slot)] = size;
    m_size = size;
    ++m_captured;
    m_mailbox.publish(m_work);
    m_captureMs = (nowSeconds() - t0) * 1e3;
    return true;
}

bool WebCameraSource::ended() const {
    return te_camera_ended() != 0;
}

unsigned WebCameraSource::textureFor(std::int64_t index, cv::Size& size) const {
    const auto slot = static_cast<std::size_t>(index % kTextures);
    if (index < 0 || m_textureFrame[slot] != index)
        return 0;
    size = m_textureSize[slot];
    return m_gl->colour[slot];
}

bool WebCameraSource::readFrame(Frame& frame) {
    // The browser thread (no pipeline) reads right after its capture(); the
    // pipeline's worker waits here until the browser thread captures. A
    // tab in the background delivers nothing for as long as it stays there:
    // that is a pause, not the end of the camera.
    if (emscripten_is_main_browser_thread())
        return m_mailbox.tryTake(frame) || (capture() && m_mailbox.tryTake(frame)) ||
               !frame.pixels.empty() || (fail("no frame from the camera yet"), false);
    while (!m_mailbox.closed())
        if (m_mailbox.take(frame, 0.25))
            return true;
    end();
    return false;
}

} // namespace te
