// The `simple` demo: the thesis's ARSimpleApp (Programs 7-11) — "id : N" at
// the centre of every marker found and a line from each marker to the next,
// drawn with OpenCV on the camera image; no 3D.
#include "Demos.hpp"

#include <thirdeye/app/App.hpp>

namespace te::demos {

namespace {

class SimpleDemo : public App {
protected:
    void render(double /*elapsed*/) override {
        Overlay draw = overlay();
        const auto& found = markers();
        for (std::size_t i = 0; i < found.size(); ++i) {
            if (i > 0)
                draw.line(found[i - 1].center, found[i].center, {255, 0, 0}, 2);
            draw.label("id : " + std::to_string(found[i].id), found[i].center);
        }
        drawBackground();
    }
};

} // namespace

DemoInfo simpleDemo() {
    return {"simple",
            "marker ids and lines between markers, drawn with OpenCV (thesis ARSimpleApp)",
            [] { return std::unique_ptr<App>(new SimpleDemo); }};
}

} // namespace te::demos
