// Private: where the effects' shaders come from. render.shaderdir names the
// shaders/ folder; the effects' files live in its effects/ subfolder.
#pragma once

#include <filesystem>
#include <thirdeye/render/Shader.hpp>

namespace te::detail {

inline ShaderLoadOptions effectsShaders(ShaderLoadOptions o) {
    std::error_code ec;
    if (!o.directory.empty() && std::filesystem::is_directory(o.directory / "effects", ec))
        o.directory /= "effects";
    return o;
}

} // namespace te::detail
