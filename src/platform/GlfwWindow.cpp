#include "LeakCheck.hpp"

#include <thirdeye/core/Error.hpp>
#include <thirdeye/platform/GlfwWindow.hpp>

// GLFW must not pull in a GL header of its own: epoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <mutex>

namespace te {

namespace {

// GLFW is process-wide state; the count initialises it with the first
// window and terminates it with the last.
std::mutex g_glfwMutex;
int g_glfwWindows = 0;

std::string glfwLastError() {
    const char* desc = nullptr;
    const int code = glfwGetError(&desc);
    if (code == GLFW_NO_ERROR)
        return "no error reported";
    return desc ? desc : "unknown GLFW error";
}

Key mapKey(int k) {
    if ((k >= GLFW_KEY_A && k <= GLFW_KEY_Z) || (k >= GLFW_KEY_0 && k <= GLFW_KEY_9))
        return static_cast<Key>(k); // GLFW uses ASCII for these, as te::Key does
    if (k >= GLFW_KEY_F1 && k <= GLFW_KEY_F12)
        return static_cast<Key>(static_cast<int>(Key::F1) + (k - GLFW_KEY_F1));
    switch (k) {
    case GLFW_KEY_SPACE:
        return Key::Space;
    case GLFW_KEY_ESCAPE:
        return Key::Escape;
    case GLFW_KEY_ENTER:
        return Key::Enter;
    case GLFW_KEY_KP_ENTER:
        return Key::Enter;
    case GLFW_KEY_TAB:
        return Key::Tab;
    case GLFW_KEY_BACKSPACE:
        return Key::Backspace;
    case GLFW_KEY_RIGHT:
        return Key::Right;
    case GLFW_KEY_LEFT:
        return Key::Left;
    case GLFW_KEY_DOWN:
        return Key::Down;
    case GLFW_KEY_UP:
        return Key::Up;
    case GLFW_KEY_PAGE_UP:
        return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN:
        return Key::PageDown;
    case GLFW_KEY_HOME:
        return Key::Home;
    case GLFW_KEY_END:
        return Key::End;
    default:
        return Key::Unknown;
    }
}

int mapMods(int m) {
    int out = 0;
    if (m & GLFW_MOD_SHIFT)
        out |= ModShift;
    if (m & GLFW_MOD_CONTROL)
        out |= ModControl;
    if (m & GLFW_MOD_ALT)
        out |= ModAlt;
    if (m & GLFW_MOD_SUPER)
        out |= ModSuper;
    return out;
}

} // namespace

struct GlfwWindow::Impl {
    GLFWwindow* window = nullptr;
};

struct GlfwWindow::Dispatch {
    static GlfwWindow& self(GLFWwindow* w) {
        return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
    }
    static void key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
        auto& cb = self(w).m_callbacks;
        if (!cb.key)
            return;
        const KeyAction a = action == GLFW_PRESS    ? KeyAction::Press
                            : action == GLFW_REPEAT ? KeyAction::Repeat
                                                    : KeyAction::Release;
        cb.key(mapKey(key), a, mapMods(mods));
    }
    static void button(GLFWwindow* w, int button, int action, int /*mods*/) {
        auto& cb = self(w).m_callbacks;
        if (!cb.mouseButton)
            return;
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        const MouseButton b = button == GLFW_MOUSE_BUTTON_LEFT     ? MouseButton::Left
                              : button == GLFW_MOUSE_BUTTON_RIGHT  ? MouseButton::Right
                              : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                                   : MouseButton::Other;
        cb.mouseButton(b, action == GLFW_PRESS, x, y);
    }
    static void cursor(GLFWwindow* w, double x, double y) {
        auto& cb = self(w).m_callbacks;
        if (cb.mouseMove)
            cb.mouseMove(x, y);
    }
    static void scroll(GLFWwindow* w, double dx, double dy) {
        auto& cb = self(w).m_callbacks;
        if (cb.scroll)
            cb.scroll(dx, dy);
    }
    static void resize(GLFWwindow* w, int width, int height) {
        auto& cb = self(w).m_callbacks;
        if (cb.resize)
            cb.resize(width, height);
    }
};

GlfwWindow::GlfwWindow(const WindowOptions& options, bool debug)
    : m_impl(std::make_unique<Impl>()) {
    {
        std::lock_guard lock(g_glfwMutex);
        if (g_glfwWindows == 0 && !glfwInit())
            throw Error("window: cannot initialise GLFW: " + glfwLastError() +
                        "; check DISPLAY/WAYLAND_DISPLAY, or use screen.mode = headless");
        ++g_glfwWindows;
    }
    auto releaseGlfw = [] {
        std::lock_guard lock(g_glfwMutex);
        if (--g_glfwWindows == 0)
            glfwTerminate();
    };

    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);

    GLFWmonitor* monitor = nullptr;
    int width = options.width, height = options.height;
    if (options.fullscreen) {
        monitor = glfwGetPrimaryMonitor();
        if (const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr) {
            width = mode->width;
            height = mode->height;
        }
    }
    m_impl->window = glfwCreateWindow(width, height, options.title.c_str(), monitor, nullptr);
    if (!m_impl->window) {
        const std::string why = glfwLastError();
        releaseGlfw();
        throw Error("window: cannot create a " + std::to_string(width) + "x" +
                    std::to_string(height) + " window with OpenGL 3.3 core: " + why +
                    "; use screen.mode = headless to render without a window");
    }
    glfwSetWindowUserPointer(m_impl->window, this);
    glfwSetKeyCallback(m_impl->window, &Dispatch::key);
    glfwSetMouseButtonCallback(m_impl->window, &Dispatch::button);
    glfwSetCursorPosCallback(m_impl->window, &Dispatch::cursor);
    glfwSetScrollCallback(m_impl->window, &Dispatch::scroll);
    glfwSetFramebufferSizeCallback(m_impl->window, &Dispatch::resize);
    glfwMakeContextCurrent(m_impl->window);
    platform::pinGlDriversForLeakCheck();
    glfwSwapInterval(options.vsync ? 1 : 0);
    try {
        queryInfo("GLFW " + std::string(glfwGetVersionString()));
    } catch (...) {
        glfwDestroyWindow(m_impl->window);
        releaseGlfw();
        throw;
    }
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(m_impl->window);
    std::lock_guard lock(g_glfwMutex);
    if (--g_glfwWindows == 0)
        glfwTerminate();
}

void GlfwWindow::makeCurrent() {
    glfwMakeContextCurrent(m_impl->window);
}

cv::Size GlfwWindow::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(m_impl->window, &w, &h);
    return {w, h};
}

void GlfwWindow::swapBuffers() {
    glfwSwapBuffers(m_impl->window);
}
void GlfwWindow::pollEvents() {
    glfwPollEvents();
}
bool GlfwWindow::shouldClose() const {
    return glfwWindowShouldClose(m_impl->window) != 0;
}
void GlfwWindow::setTitle(const std::string& title) {
    glfwSetWindowTitle(m_impl->window, title.c_str());
}
void GlfwWindow::setVsync(bool on) {
    glfwMakeContextCurrent(m_impl->window);
    glfwSwapInterval(on ? 1 : 0);
}
void GlfwWindow::requestClose() {
    glfwSetWindowShouldClose(m_impl->window, GLFW_TRUE);
}

} // namespace te
