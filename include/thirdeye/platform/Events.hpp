// Events: keyboard, mouse and window events delivered by a GlContext that
// has a window (GlfwWindow). Headless contexts never call them.
//
// Key values for letters and digits are their ASCII codes ('A'..'Z',
// '0'..'9'), so `key == te::Key('S')` reads naturally; the named keys below
// cover what the framework binds. Callbacks are plain std::function members:
// set the ones you need, leave the rest empty.
//
//   te::EventCallbacks cb;
//   cb.key = [&](te::Key k, te::KeyAction a, int) { if (k == te::Key::Escape) quit = true; };
//   context.setCallbacks(cb);
#pragma once

#include <functional>

namespace te {

enum class Key : int {
    Unknown = -1,
    Space = 32,
    Escape = 256,
    Enter,
    Tab,
    Backspace,
    Right,
    Left,
    Down,
    Up,
    PageUp,
    PageDown,
    Home,
    End,
    F1 = 290, // F1..F12 are consecutive
};

/// Letters ('A'..'Z', upper case) and digits map to their ASCII code.
constexpr Key keyFromChar(char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<Key>(c - 'a' + 'A') : static_cast<Key>(c);
}

enum class KeyAction { Press, Repeat, Release };
enum class MouseButton { Left, Right, Middle, Other };

/// Modifier bits passed with key and mouse events.
enum KeyModifier : int { ModShift = 1, ModControl = 2, ModAlt = 4, ModSuper = 8 };

/// What a GlContext calls for window events (any may be empty); te::App sets them.
struct EventCallbacks {
    /// A key pressed, repeated or released; `mods` holds KeyModifier bits.
    std::function<void(Key, KeyAction, int mods)> key{};
    /// Button pressed (true) or released, at the cursor position (window pixels, y down).
    std::function<void(MouseButton, bool pressed, double x, double y)> mouseButton{};
    /// The cursor moved to (x, y) in window pixels, y down.
    std::function<void(double x, double y)> mouseMove{};
    /// Wheel or touchpad scroll by (dx, dy) notches.
    std::function<void(double dx, double dy)> scroll{};
    /// New framebuffer size in pixels.
    std::function<void(int width, int height)> resize{};
};

/// Something drawn over the image that takes window input before the
/// application does (a panel under the mouse, a text field being typed in):
/// each returns true when it used the event. te::App::addInputHandler().
class InputHandler {
public:
    virtual ~InputHandler() = default;
    /// A key event (EventCallbacks::key); true when used.
    virtual bool key(Key /*key*/, KeyAction /*action*/, int /*mods*/) { return false; }
    /// A button pressed or released; true when used.
    virtual bool mouseButton(MouseButton /*button*/, bool /*pressed*/) { return false; }
    /// The cursor moved (window pixels, y down); true when used.
    virtual bool mouseMove(double /*x*/, double /*y*/) { return false; }
    /// A scroll; true when used.
    virtual bool scroll(double /*dx*/, double /*dy*/) { return false; }
};

} // namespace te
