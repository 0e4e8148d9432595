#include <algorithm>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/scene/SceneObject.hpp>
#include <thirdeye/scene/SceneOptions.hpp>

namespace te {

void SceneObject::load(const ParameterList& c) {
    const auto o = readOptions<SceneOptions>(c);
    const auto& colour = o.color;
    const Material base{.name = "scene.color",
                        .diffuse = {colour[0], colour[1], colour[2], 1.0f},
                        .specular = glm::vec3(0.3f),
                        .shininess = 48.0f};
    const std::string& file = o.file;
    ModelData data;
    bool zUp = true;
    if (file.empty()) {
        data = ModelData::fromMesh(MeshData::shape(o.shape), base);
    } else {
        try {
            data = ModelData::load(file);
        } catch (const Error& e) {
            throw Error(c.locationOf("scene.file").str() + ": scene.file: " + e.what());
        }
        data.materials.back() = base;
        zUp = o.up == "z";
    }
    glm::mat4 orient(1.0f);
    if (!zUp)
        orient = glm::rotate(glm::mat4(1), glm::half_pi<float>(), glm::vec3(1, 0, 0));
    orient = glm::rotate(glm::mat4(1), glm::radians(o.tilt), glm::vec3(1, 0, 0)) * orient;
    // Stand the oriented model on z = 0, centred, scaled to scene.size.
    const Bounds ob = worldBounds(data.bounds(), orient);
    const float extent = std::max({ob.size().x, ob.size().y, ob.size().z});
    const float scale = extent > 0 ? o.size / extent : 1.0f;
    const auto& offset = o.offset;
    const glm::vec2 at = offset.size() >= 2 ? glm::vec2(offset[0], offset[1]) : glm::vec2(0);
    place = glm::translate(glm::mat4(1), {at.x, at.y, o.lift});
    fit = glm::scale(glm::mat4(1), glm::vec3(scale)) *
          glm::translate(glm::mat4(1), -glm::vec3(ob.center().x, ob.center().y, ob.min.z)) * orient;
    model = Model(data);
    bounds = worldBounds(data.bounds(), place * fit);
    spin = glm::radians(o.spin);
    hasCompanion = o.companion;
    if (hasCompanion) {
        const float r = 0.18f * o.size;
        companion = Model(ModelData::fromMesh(
            MeshData::sphere(r), {.diffuse = {0.35f, 0.7f, 0.4f, 1.0f}, .shininess = 64.0f}));
        const glm::vec3 beside(bounds.max.x + 1.6f * r, bounds.center().y,
                               0.75f * bounds.max.z + r);
        companionFit = glm::translate(glm::mat4(1), beside); // beside `bounds`, on the marker
    }
}

} // namespace te
