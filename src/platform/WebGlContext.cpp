#include <GLES3/gl3.h>
#include <cmath>
#include <cstring>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/platform/WebGlContext.hpp>
#include <vector>

namespace te {

namespace {

Key mapKey(const EmscriptenKeyboardEvent& e) {
    // `code` names the physical key ("KeyA", "Digit1"): letters and digits
    // read the same whatever the layout, as GLFW's key codes do.
    const char* code = e.code;
    if (std::strncmp(code, "Key", 3) == 0 && code[3] >= 'A' && code[3] <= 'Z' && !code[4])
        return static_cast<Key>(code[3]);
    if (std::strncmp(code, "Digit", 5) == 0 && code[5] >= '0' && code[5] <= '9' && !code[6])
        return static_cast<Key>(code[5]);
    if (code[0] == 'F' && code[1] >= '1' && code[1] <= '9') {
        const int n = std::atoi(code + 1);
        if (n >= 1 && n <= 12)
            return static_cast<Key>(static_cast<int>(Key::F1) + n - 1);
    }
    struct Named {
        const char* key;
        Key value;
    };
    static constexpr Named named[] = {
        {" ", Key::Space},        {"Escape", Key::Escape},       {"Enter", Key::Enter},
        {"Tab", Key::Tab},        {"Backspace", Key::Backspace}, {"ArrowRight", Key::Right},
        {"ArrowLeft", Key::Left}, {"ArrowDown", Key::Down},      {"ArrowUp", Key::Up},
        {"PageUp", Key::PageUp},  {"PageDown", Key::PageDown},   {"Home", Key::Home},
        {"End", Key::End},
    };
    for (const auto& n : named)
        if (std::strcmp(e.key, n.key) == 0)
            return n.value;
    return Key::Unknown;
}

int mapMods(EM_BOOL shift, EM_BOOL ctrl, EM_BOOL alt, EM_BOOL meta) {
    return (shift ? ModShift : 0) | (ctrl ? ModControl : 0) | (alt ? ModAlt : 0) |
           (meta ? ModSuper : 0);
}

MouseButton mapButton(unsigned short b) {
    // DOM: 0 left, 1 middle, 2 right.
    return b == 0   ? MouseButton::Left
           : b == 1 ? MouseButton::Middle
           : b == 2 ? MouseButton::Right
                    : MouseButton::Other;
}

// One input event, queued by the html5 callbacks (which run between
// animation frames) and delivered from pollEvents(), so the app sees them
// at the same point of its step() as on the desktop.
struct Event {
    enum Kind { KeyEv, Button, Move, Wheel, Resize } kind;
    Key key = Key::Unknown;
    KeyAction action = KeyAction::Press;
    int mods = 0;
    MouseButton button = MouseButton::Left;
    bool pressed = false;
    double x = 0, y = 0;
};

} // namespace

struct WebGlContext::Impl {
    std::string selector;
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle = 0;
    WindowOptions options;
    cv::Size size;
    double scale = 1; // device pixels per CSS pixel of the canvas
    std::vector<Event> queue;

    // Drawing buffer = CSS size x devicePixelRatio (the requested size while
    // the canvas has no layout yet).
    bool updateSize() {
        double cssW = 0, cssH = 0;
        emscripten_get_element_css_size(selector.c_str(), &cssW, &cssH);
        const double dpr = emscripten_get_device_pixel_ratio();
        cv::Size want(options.width, options.height);
        if (cssW > 0 && cssH > 0) {
            want = {static_cast<int>(std::lround(cssW * dpr)),
                    static_cast<int>(std::lround(cssH * dpr))};
            scale = dpr;
        } else {
            scale = 1;
        }
        if (want == size)
            return false;
        emscripten_set_canvas_element_size(selector.c_str(), want.width, want.height);
        size = want;
        return true;
    }
};

struct WebGlContext::Dispatch {
    static EM_BOOL key(int type, const EmscriptenKeyboardEvent* e, void* user) {
        auto& self = *static_cast<WebGlContext*>(user);
        Event ev{.kind = Event::KeyEv};
        ev.key = mapKey(*e);
        ev.action = type == EMSCRIPTEN_EVENT_KEYUP ? KeyAction::Release
                    : e->repeat                    ? KeyAction::Repeat
                                                   : KeyAction::Press;
        ev.mods = mapMods(e->shiftKey, e->ctrlKey, e->altKey, e->metaKey);
        self.m_impl->queue.push_back(ev);
        // Tab, Space and the arrows would move the focus or scroll the page;
        // the rest keeps its browser meaning (Ctrl-R, F5, F12, typing).
        const Key k = ev.key;
        return k == Key::Tab || k == Key::Space || k == Key::Left || k == Key::Right ||
               k == Key::Up || k == Key::Down || k == Key::PageUp || k == Key::PageDown;
    }
    static EM_BOOL mouse(int type, const EmscriptenMouseEvent* e, void* user) {
        auto& self = *static_cast<WebGlContext*>(user);
        const double s = self.m_impl->scale;
        Event ev{.kind = type == EMSCRIPTEN_EVENT_MOUSEMOVE ? Event::Move : Event::Button};
        ev.x = static_cast<double>(e->targetX) * s;
        ev.y = static_cast<double>(e->targetY) * s;
        ev.button = mapButton(e->button);
        ev.pressed = type == EMSCRIPTEN_EVENT_MOUSEDOWN;
        self.m_impl->queue.push_back(ev);
        return type != EMSCRIPTEN_EVENT_MOUSEMOVE;
    }
    static EM_BOOL wheel(int, const EmscriptenWheelEvent* e, void* user) {
        auto& self = *static_cast<WebGlContext*>(user);
        // GLFW reports one unit per notch; DOM pixel deltas are ~100 per notch.
        const double unit = e->deltaMode == DOM_DELTA_PIXEL  ? 100.0
                            : e->deltaMode == DOM_DELTA_LINE ? 3.0
                                                             : 1.0;
        Event ev{.kind = Event::Wheel};
        ev.x = -e->deltaX / unit;
        ev.y = -e->deltaY / unit; // DOM: positive is down; GLFW: positive is up
        self.m_impl->queue.push_back(ev);
        return EM_TRUE;
    }
    static EM_BOOL resize(int, const EmscriptenUiEvent*, void* user) {
        auto& self = *static_cast<WebGlContext*>(user);
        self.m_impl->queue.push_back(Event{.kind = Event::Resize});
        return EM_FALSE;
    }
};

WebGlContext::WebGlContext(const WindowOptions& options, const std::string& selector)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->selector = selector;
    m_impl->options = options;
    m_impl->updateSize();

    EmscriptenWebGLContextAttributes attrs;
    emscripten_webgl_init_context_attributes(&attrs);
    attrs.majorVersion = 2;
    attrs.minorVersion = 0;
    attrs.alpha = EM_FALSE;
    attrs.depth = EM_FALSE; // the app renders into its own framebuffer
    attrs.stencil = EM_FALSE;
    // A multisampled drawing buffer cannot be the destination of the
    // present blit (ES 3.0); render.samples gives MSAA in the target instead.
    attrs.antialias = EM_FALSE;
    // Keeps the last frame on the canvas for screenshots and toDataURL().
    attrs.preserveDrawingBuffer = EM_TRUE;
    attrs.powerPreference = EM_WEBGL_POWER_PREFERENCE_HIGH_PERFORMANCE;
    m_impl->handle = emscripten_webgl_create_context(selector.c_str(), &attrs);
    if (m_impl->handle <= 0)
        throw Error("WebGL2: cannot create a context on the canvas '" + selector + "' (error " +
                    std::to_string(static_cast<long>(m_impl->handle)) +
                    "); this browser or device has no WebGL2, or it is disabled: enable hardware "
                    "acceleration, or try another browser");
    emscripten_webgl_make_context_current(m_impl->handle);

    const char* canvas = selector.c_str();
    emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, this, EM_TRUE, &Dispatch::key);
    emscripten_set_keyup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, this, EM_TRUE, &Dispatch::key);
    emscripten_set_mousedown_callback(canvas, this, EM_TRUE, &Dispatch::mouse);
    emscripten_set_mouseup_callback(canvas, this, EM_TRUE, &Dispatch::mouse);
    emscripten_set_mousemove_callback(canvas, this, EM_TRUE, &Dispatch::mouse);
    emscripten_set_wheel_callback(canvas, this, EM_TRUE, &Dispatch::wheel);
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, this, EM_FALSE,
                                   &Dispatch::resize);
    queryInfo("WebGL2 (emscripten html5, canvas " + selector + ")");
}

WebGlContext::~WebGlContext() {
    const char* canvas = m_impl->selector.c_str();
    emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, nullptr);
    emscripten_set_keyup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, nullptr);
    emscripten_set_mousedown_callback(canvas, nullptr, EM_TRUE, nullptr);
    emscripten_set_mouseup_callback(canvas, nullptr, EM_TRUE, nullptr);
    emscripten_set_mousemove_callback(canvas, nullptr, EM_TRUE, nullptr);
    emscripten_set_wheel_callback(canvas, nullptr, EM_TRUE, nullptr);
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, nullptr);
    if (m_impl->handle > 0)
        emscripten_webgl_destroy_context(m_impl->handle);
}

void WebGlContext::makeCurrent() {
    emscripten_webgl_make_context_current(m_impl->handle);
}

cv::Size WebGlContext::framebufferSize() const {
    return m_impl->size;
}

void WebGlContext::pollEvents() {
    // CSS layout changes without a window resize (the page's own layout,
    // orientation) are caught here too.
    if (m_impl->updateSize())
        m_impl->queue.push_back(Event{.kind = Event::Resize});
    std::vector<Event> events;
    events.swap(m_impl->queue);
    const auto& cb = m_callbacks;
    for (const Event& e : events) {
        switch (e.kind) {
        case Event::KeyEv:
            if (cb.key)
                cb.key(e.key, e.action, e.mods);
            break;
        case Event::Button:
            if (cb.mouseButton)
                cb.mouseButton(e.button, e.pressed, e.x, e.y);
            break;
        case Event::Move:
            if (cb.mouseMove)
                cb.mouseMove(e.x, e.y);
            break;
        case Event::Wheel:
            if (cb.scroll)
                cb.scroll(e.x, e.y);
            break;
        case Event::Resize:
            m_impl->updateSize();
            if (cb.resize)
                cb.resize(m_impl->size.width, m_impl->size.height);
            break;
        }
    }
}

void WebGlContext::setTitle(const std::string& title) {
    emscripten_set_window_title(title.c_str());
}

} // namespace te
