#include <algorithm>
#include <backends/imgui_impl_opengl3.h>
#include <cmath>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <map>
#include <render/Gl.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/ui/gl/TuningPanel.hpp>

namespace te {

struct TuningPanel::Impl {
    ImGuiContext* context = nullptr;
    std::map<std::string, std::string, std::less<>> errors; // per key, the last refusal
    std::map<std::string, std::string, std::less<>> texts;  // strings being edited
};

namespace {

float asFloat(const Value& v) {
    return v.type() == ValueType::Int ? static_cast<float>(v.asInt())
                                      : static_cast<float>(v.asFloat());
}

bool isPowerOfTwoKey(const ParamSpec& p) {
    return p.type == ValueType::Int && p.checkDoc.find("power of two") != std::string::npos &&
           p.minValue && p.maxValue;
}

bool isColour(const ParamSpec& p) {
    return p.path.find("color") != std::string::npos || p.path.find("tint") != std::string::npos;
}

} // namespace

TuningPanel::TuningPanel(ParameterPanel& model, TuningPanelOptions options)
    : m_model(model), m_options(std::move(options)), m_impl(std::make_unique<Impl>()) {
    IMGUI_CHECKVERSION();
    m_impl->context = ImGui::CreateContext();
    ImGui::SetCurrentContext(m_impl->context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.92f;
#if defined(__EMSCRIPTEN__)
    const char* version = "#version 300 es";
#else
    const char* version = "#version 330 core";
#endif
    if (!ImGui_ImplOpenGL3_Init(version)) {
        ImGui::DestroyContext(m_impl->context);
        throw Error("tuning panel: ImGui's OpenGL 3 backend did not start");
    }
}

TuningPanel::~TuningPanel() {
    ImGui::SetCurrentContext(m_impl->context);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(m_impl->context);
}

void TuningPanel::setWindowMapping(cv::Size window, cv::Size target, cv::Rect shown) {
    m_window = window;
    m_target = target;
    m_shown = shown;
}

bool TuningPanel::mouseMove(double x, double y) {
    ImGui::SetCurrentContext(m_impl->context);
    double tx = x, ty = y;
    if (m_shown.area() > 0 && m_target.area() > 0) {
        const double top = m_window.height - (m_shown.y + m_shown.height);
        tx = (x - m_shown.x) * m_target.width / m_shown.width;
        ty = (y - top) * m_target.height / m_shown.height;
    }
    ImGui::GetIO().MousePos = ImVec2(static_cast<float>(tx), static_cast<float>(ty));
    return m_options.visible && ImGui::GetIO().WantCaptureMouse;
}

bool TuningPanel::mouseButton(MouseButton button, bool pressed) {
    ImGui::SetCurrentContext(m_impl->context);
    const int b = button == MouseButton::Left ? 0 : button == MouseButton::Right ? 1 : 2;
    ImGui::GetIO().MouseDown[b] = pressed;
    return m_options.visible && ImGui::GetIO().WantCaptureMouse;
}

bool TuningPanel::scroll(double dx, double dy) {
    ImGui::SetCurrentContext(m_impl->context);
    ImGui::GetIO().MouseWheelH += static_cast<float>(dx);
    ImGui::GetIO().MouseWheel += static_cast<float>(dy);
    return m_options.visible && ImGui::GetIO().WantCaptureMouse;
}

bool TuningPanel::key(Key key, KeyAction action, int /*mods*/) {
    ImGui::SetCurrentContext(m_impl->context);
    if (action == KeyAction::Press && (key == Key::Tab || key == Key::F1) &&
        !ImGui::GetIO().WantTextInput) {
        m_options.visible = !m_options.visible;
        return true;
    }
    return m_options.visible && ImGui::GetIO().WantCaptureKeyboard;
}

bool TuningPanel::save() {
    try {
        m_model.save(m_options.saveFile);
        m_status = "saved to " + m_options.saveFile.string();
        return true;
    } catch (const Error& e) {
        m_status = e.what();
        return false;
    }
}

void TuningPanel::drawEntry(const PanelEntry& e) {
    const ParamSpec& p = *e.spec;
    const std::string label =
        p.path.size() > e.group.size() + 1 ? p.path.substr(e.group.size() + 1) : p.path;
    const Value& v = m_model.value(p.path);
    Value next;
    bool edited = false;
    ImGui::PushID(p.path.c_str());
    switch (p.type) {
    case ValueType::Bool: {
        bool b = v.asBool();
        if (ImGui::Checkbox(label.c_str(), &b))
            next = Value(b), edited = true;
        break;
    }
    case ValueType::Int: {
        int i = static_cast<int>(v.asInt());
        if (isPowerOfTwoKey(p)) {
            const std::string current = std::to_string(i);
            if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
                for (auto n = static_cast<std::int64_t>(*p.minValue);
                     n <= static_cast<std::int64_t>(*p.maxValue); n *= 2)
                    if (ImGui::Selectable(std::to_string(n).c_str(), n == i))
                        next = Value(n), edited = true;
                ImGui::EndCombo();
            }
        } else if (p.minValue && p.maxValue && *p.maxValue - *p.minValue <= 100000) {
            if (ImGui::SliderInt(label.c_str(), &i, static_cast<int>(*p.minValue),
                                 static_cast<int>(*p.maxValue)))
                next = Value(i), edited = true;
        } else if (ImGui::InputInt(label.c_str(), &i)) {
            next = Value(i), edited = true;
        }
        break;
    }
    case ValueType::Float: {
        float f = asFloat(v);
        if (p.minValue && p.maxValue) {
            const float lo = static_cast<float>(*p.minValue), hi = static_cast<float>(*p.maxValue);
            const ImGuiSliderFlags flags =
                (lo > 0 && hi / lo >= 100) ? ImGuiSliderFlags_Logarithmic : 0;
            if (ImGui::SliderFloat(label.c_str(), &f, lo, hi, "%.4g", flags))
                next = Value(static_cast<double>(f)), edited = true;
        } else if (ImGui::DragFloat(label.c_str(), &f, 0.001f, 0, 0, "%.4g")) {
            next = Value(static_cast<double>(f)), edited = true;
        }
        break;
    }
    case ValueType::String: {
        const std::string& s = v.asString();
        if (!p.choices.empty()) {
            if (ImGui::BeginCombo(label.c_str(), s.c_str())) {
                for (const auto& c : p.choices)
                    if (ImGui::Selectable(c.c_str(), c == s))
                        next = Value(c), edited = true;
                ImGui::EndCombo();
            }
        } else {
            auto it = m_impl->texts.try_emplace(p.path, s).first;
            ImGui::InputText(label.c_str(), &it->second);
            if (ImGui::IsItemDeactivatedAfterEdit())
                next = Value(it->second), edited = true;
            else if (!ImGui::IsItemActive())
                it->second = s;
        }
        break;
    }
    case ValueType::List: {
        const Value::List& list = v.isList() ? v.asList() : Value::List{v};
        const bool floats = p.elementType == ValueType::Float || p.elementType == ValueType::Int;
        if (floats && list.size() >= 2 && list.size() <= 4) {
            float f[4] = {0, 0, 0, 0};
            for (std::size_t k = 0; k < list.size(); ++k)
                f[k] = asFloat(list[k]);
            bool changed = false;
            if (list.size() == 3 && isColour(p))
                changed = ImGui::ColorEdit3(label.c_str(), f);
            else if (list.size() == 2)
                changed = ImGui::DragFloat2(label.c_str(), f, 0.001f, 0, 0, "%.4g");
            else if (list.size() == 3)
                changed = ImGui::DragFloat3(label.c_str(), f, 0.001f, 0, 0, "%.4g");
            else
                changed = ImGui::DragFloat4(label.c_str(), f, 0.001f, 0, 0, "%.4g");
            if (changed) {
                Value::List out;
                for (std::size_t k = 0; k < list.size(); ++k) {
                    if (p.elementType == ValueType::Int)
                        out.emplace_back(static_cast<std::int64_t>(std::lround(f[k])));
                    else
                        out.emplace_back(static_cast<double>(f[k]));
                }
                next = Value(out), edited = true;
            }
        } else {
            ImGui::Text("%s = %s", label.c_str(), v.toPlf().c_str());
        }
        break;
    }
    case ValueType::Group:
        break;
    }
    if (ImGui::IsItemHovered() && !p.doc.empty())
        ImGui::SetTooltip("%s%s%s", p.doc.c_str(),
                          p.unitName.empty() ? "" : "\nunit: ", p.unitName.c_str());
    if (edited) {
        if (auto problem = m_model.set(p.path, next))
            m_impl->errors[p.path] = *problem;
        else
            m_impl->errors.erase(p.path);
    }
    if (auto it = m_impl->errors.find(p.path); it != m_impl->errors.end())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", it->second.c_str());
    ImGui::PopID();
}

void TuningPanel::draw(cv::Size targetSize, const Stats& stats, double fps) {
    ImGui::SetCurrentContext(m_impl->context);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize =
        ImVec2(static_cast<float>(targetSize.width), static_cast<float>(targetSize.height));
    const double now = nowSeconds();
    io.DeltaTime = m_lastTime > 0 ? static_cast<float>(std::max(1e-4, now - m_lastTime)) : 1 / 60.f;
    m_lastTime = now;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    if (m_options.visible) {
        ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(380, std::min(620.0f, io.DisplaySize.y - 20)),
                                 ImGuiCond_FirstUseEver);
        ImGui::Begin(m_options.title.c_str());
        ImGui::Text("%.1f fps   (Tab hides this panel)", fps);
        const std::string button = "Save to " + m_options.saveFile.string();
        if (ImGui::Button(button.c_str()))
            save();
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        m_saveButton = cv::Rect2d(a.x, a.y, b.x - a.x, b.y - a.y);
        if (m_model.restartPending())
            ImGui::TextWrapped("Groups marked 'applies at the next start' take effect when the "
                               "program runs again with the saved file.");
        if (!m_status.empty())
            ImGui::TextWrapped("%s", m_status.c_str());
        ImGui::Separator();
        if (ImGui::CollapsingHeader("timings (median ms, 95th percentile)",
                                    ImGuiTreeNodeFlags_DefaultOpen)) {
            for (const auto& s : stats.summary())
                if (s.count > 0)
                    ImGui::Text("%-12s %7.2f  %7.2f", s.name.c_str(), s.median, s.p95);
        }
        bool first = true;
        for (const auto& g : m_model.groups()) {
            const ImGuiTreeNodeFlags open = first ? ImGuiTreeNodeFlags_DefaultOpen : 0;
            first = false;
            bool restart = false;
            for (const auto& e : m_model.entries())
                restart = restart || (e.group == g && e.restart);
            const std::string header = restart ? g + " (applies at the next start)" : g;
            if (!ImGui::CollapsingHeader(header.c_str(), open))
                continue;
            ImGui::PushItemWidth(-170);
            for (const auto& e : m_model.entries())
                if (e.group == g)
                    drawEntry(e);
            ImGui::PopItemWidth();
        }
        ImGui::End();
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

} // namespace te
