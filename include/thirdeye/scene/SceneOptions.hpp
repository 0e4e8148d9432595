// SceneOptions: the `scene` and `ui` groups of the effects demos — the
// virtual object (a model file or a procedural shape), where it stands on
// the marker, how the effects' world is anchored, and the tuning panel.
//
//   scene = { shape = torus; size = 0.05; spin = 20; pose = { mode = tracked; } }
//   ui = { panel = true; savefile = tuned.plf; }
//
//   te::declareSceneParameters(schema, "torus", 0.05);  // + shadow/refraction/light keys
//   auto o = te::readOptions<te::SceneOptions>(config);
#pragma once

#include <string>
#include <thirdeye/config/Schema.hpp>
#include <vector>

namespace te {

class Binder;

/// scene.* and ui.*: the object, where it stands, and the tuning panel.
struct SceneOptions {
    std::string file;                      ///< OBJ or glTF; empty: the procedural `shape`
    std::string shape = "torus";           ///< cube, sphere, torus
    std::string up = "y";                  ///< the file's up axis: y or z
    float size = 0.05f;                    ///< largest extent, m
    float tilt = 0;                        ///< deg about the marker's x axis
    float lift = 0;                        ///< m above the marker
    std::vector<float> offset{0.0f, 0.0f}; ///< m: x, y from the marker's centre where it stands
    std::vector<float> color{0.85f, 0.55f,
                             0.2f}; ///< r, g, b in 0..1 of shapes and parts without a material
    float spin = 20;                ///< deg/s about the marker's normal
    bool companion = true;          ///< a small ball floating beside the object
    bool everyMarker = true;        ///< an object on every marker found, not just the anchor
    /// Marker whose coordinates are the effects' world (-1: the first found;
    /// a tracked board takes precedence).
    int anchor = -1;
    std::string poseMode = "tracked"; ///< tracked, fixed, corners
    ///@{
    /// fixed: world -> OpenCV camera (Rodrigues rotation; translation, m).
    std::vector<double> rvec{0.0, 0.0, 0.0}, tvec{0.0, 0.0, 0.5};
    ///@}
    ///@{
    /// corners: the image x, y of a rectangle's corners (TL, TR, BR, BL; 8
    /// values) and its width and height (m), centred on the world origin.
    std::vector<double> corners{}, poseSize{0.168, 0.238};
    ///@}
    bool panel = true;                           ///< the tuning panel in a window (ui.panel)
    std::string saveFile = "thirdeye-tuned.plf"; ///< where its Save button writes (ui.savefile)
};

void describe(Binder& b, SceneOptions& o);

/// Declares the effects' groups (shadow, refraction, light) and scene.* /
/// ui.* with `shape` and `size` as the demo's defaults for the object.
void declareSceneParameters(Schema& schema, const std::string& shape, double size);

} // namespace te
