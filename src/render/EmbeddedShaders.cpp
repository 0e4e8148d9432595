#include <algorithm>
#include <cstddef>
#include <thirdeye/render/EmbeddedShaders.hpp>

namespace te::detail {
struct EmbeddedShaderEntry {
    std::string_view name;
    std::string_view source;
};
extern const EmbeddedShaderEntry kEmbeddedShaders[];
extern const std::size_t kEmbeddedShaderCount;
} // namespace te::detail

namespace te {

std::optional<std::string_view> embeddedShader(std::string_view name) {
    const auto* begin = detail::kEmbeddedShaders;
    const auto* end = begin + detail::kEmbeddedShaderCount;
    // The generator sorts entries by name.
    const auto* it = std::lower_bound(begin, end, name,
                                      [](const auto& e, std::string_view n) { return e.name < n; });
    if (it != end && it->name == name)
        return it->source;
    return std::nullopt;
}

std::vector<std::string_view> embeddedShaderNames() {
    std::vector<std::string_view> names;
    for (std::size_t i = 0; i < detail::kEmbeddedShaderCount; ++i)
        names.push_back(detail::kEmbeddedShaders[i].name);
    return names;
}

} // namespace te
