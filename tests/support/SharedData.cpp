#include "SharedData.hpp"

#include <cstdlib>
#include <string>

namespace te::test {

std::optional<std::filesystem::path> findSharedData() {
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("THIRDEYE_SHARED_DATA"); env && *env) {
        if (fs::is_directory(env))
            return fs::path(env);
        return std::nullopt;
    }
    const fs::path candidate = fs::path(THIRDEYE_SOURCE_DIR).parent_path() / "shared" / "data";
    if (fs::is_directory(candidate))
        return candidate;
    return std::nullopt;
}

bool sharedDataRequired() {
    const char* env = std::getenv("THIRDEYE_REQUIRE_SHARED_DATA");
    return env && std::string(env) == "1";
}

} // namespace te::test
