// TuningPanel: the live tuning panel (Dear ImGui; the thesis used
// AntTweakBar) over a te::ParameterPanel — a widget for every parameter of
// its groups (checkbox, slider, combo box, colour, vector), the frame rate
// and the per-stage timings of a te::Stats, and a button that writes the
// current values to a .plf file (te::ParameterList::save: atomic).
//
// It draws with ImGui's OpenGL 3 backend into the bound framebuffer (the
// app's render target, so it also shows in a recording of the window) and
// takes its input from te::App's event handlers — mouse position in window
// pixels, buttons, wheel — mapped onto the target where the window shows it.
// No GLFW code: windows stay the platform module's business.
//
// Ownership: holds the ImGui context; one panel at a time; needs a current
// GL context for its whole life. Tab (or F1) shows and hides it.
//
//   te::ParameterPanel model(schema(), config(), {"shadow", "light"}, {"tracker"});
//   te::TuningPanel panel(model, {.saveFile = "tuned.plf"});
//   // in render(), last:  panel.draw(targetSize(), stats(), fps());
//   // in onMouseMove():   if (!panel.mouseMove(x, y)) App::onMouseMove(x, y);
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core/types.hpp>
#include <string>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/platform/Events.hpp>
#include <thirdeye/ui/ParameterPanel.hpp>

namespace te {

/// How the tuning panel looks and where it saves.
struct TuningPanelOptions {
    std::filesystem::path saveFile = "thirdeye-tuned.plf"; ///< where "Save" writes
    bool visible = true;                                   ///< shown at start (Tab toggles)
    std::string title = "ThirdEye tuning";                 ///< the window title bar's text
};

/// The ImGui window over a ParameterPanel (see the top of this file).
class TuningPanel {
public:
    /// A panel editing `model` (which must outlive it); needs a GL context.
    TuningPanel(ParameterPanel& model, TuningPanelOptions options = {});
    ~TuningPanel();
    TuningPanel(const TuningPanel&) = delete;
    TuningPanel& operator=(const TuningPanel&) = delete;

    /// How the window shows the target: `window` pixels (framebuffer size),
    /// the target in `shown` (GL convention, as te::App::present() blits it).
    void setWindowMapping(cv::Size window, cv::Size target, cv::Rect shown);

    ///@{
    /// Input in window pixels (y down); each returns true when the panel used it.
    bool mouseMove(double x, double y);
    bool mouseButton(MouseButton button, bool pressed);
    bool scroll(double dx, double dy);
    bool key(Key key, KeyAction action, int mods);
    ///@}

    /// Draws into the bound framebuffer of `targetSize` (after the scene).
    void draw(cv::Size targetSize, const Stats& stats, double fps);

    bool visible() const { return m_options.visible; } ///< it is drawn
    void setVisible(bool v) { m_options.visible = v; } ///< shows or hides it
    /// The last save's outcome ("saved to ..." or the error), empty before.
    const std::string& status() const { return m_status; }
    /// Writes the model's values to options.saveFile now (what the button does).
    bool save();
    /// Where the Save button was last drawn (target pixels, y down), for tests.
    cv::Rect2d saveButton() const { return m_saveButton; }

private:
    void drawEntry(const PanelEntry& entry);

    ParameterPanel& m_model;
    TuningPanelOptions m_options;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    std::string m_status;
    cv::Rect2d m_saveButton;
    cv::Size m_window, m_target;
    cv::Rect m_shown;
    double m_lastTime = 0;
};

} // namespace te
