// SceneObject: the virtual object of the effects demos — a model file or a
// procedural shape (scene.*) oriented, scaled to scene.size and stood on
// z = 0 of its marker, turning about the marker's normal, with an optional
// companion ball floating beside it (objects shadowing each other).
//
//   te::SceneObject object;
//   object.load(config);                        // GL context current
//   const glm::mat4 turn = object.turn(elapsed);
//   pass.draw(object.model, object.transform(placement, turn));
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp> // worldBounds
#include <thirdeye/render/Model.hpp>
#include <vector>

namespace te {

/// The demo's object (scene.*) and its companion ball, fitted to stand on a marker.
struct SceneObject {
    Model model;                  ///< the object (scene.file or scene.shape)
    glm::mat4 fit{1.0f};          ///< model -> its spot, standing on z = 0
    glm::mat4 place{1.0f};        ///< its spot on the marker (scene.offset, scene.lift)
    Bounds bounds;                ///< after fit and place
    Model companion;              ///< the small ball beside it (scene.companion)
    glm::mat4 companionFit{1.0f}; ///< companion model -> its spot beside the object
    bool hasCompanion = false;    ///< scene.companion is on and the ball was built
    ///@{
    /// Turn about the marker's normal: speed (rad/s, from scene.spin) and the
    /// angle reached (rad).
    float spin = 0, angle = 0;
    ///@}

    /// Builds the object and its companion from scene.* (te::Error naming
    /// scene.file when the model cannot be loaded). Needs a GL context.
    void load(const ParameterList& config);
    /// The spin about the marker's normal after `elapsed` more seconds.
    glm::mat4 turn(double elapsed) {
        angle += static_cast<float>(elapsed) * spin;
        return glm::rotate(glm::mat4(1), angle, glm::vec3(0, 0, 1));
    }
    /// The object's model -> world for a placement and the current turn.
    glm::mat4 transform(const glm::mat4& placement, const glm::mat4& turn) const {
        return placement * place * turn * fit;
    }
    /// World bounds of every placed copy (for the shadow map's frustum).
    Bounds placedBounds(const std::vector<glm::mat4>& placements, const glm::mat4& turn) const {
        Bounds all;
        for (const auto& p : placements) {
            all.extend(worldBounds(model.bounds(), transform(p, turn)));
            if (hasCompanion)
                all.extend(worldBounds(companion.bounds(), p * companionFit));
        }
        return all;
    }
};

} // namespace te
