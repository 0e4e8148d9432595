// Private: binding the effects' textures without leaving another texture
// unit active — te::Texture's uploads bind on the active unit, so a later
// upload would otherwise replace, say, the shadow map on its unit.
#pragma once

#include <render/Gl.hpp>
#include <thirdeye/render/Texture.hpp>

namespace te::detail {

inline void bindOnUnit(const Texture& texture, int unit) {
    texture.bind(unit);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace te::detail
