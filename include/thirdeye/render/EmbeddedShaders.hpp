// EmbeddedShaders: the GLSL files of shaders/ compiled into the binary at
// build time (a generated .cpp of raw string literals), so an installed
// program needs no shader files. Shader::load() looks names up here unless
// render.shaderdir holds a file of that name.
//
//   auto src = te::embeddedShader("model.frag");   // std::nullopt when unknown
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace te {

/// The source embedded under `name` (a file name in shaders/, e.g. "model.frag").
std::optional<std::string_view> embeddedShader(std::string_view name);
/// Every embedded name, sorted.
std::vector<std::string_view> embeddedShaderNames();

} // namespace te
