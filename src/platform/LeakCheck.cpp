#include "LeakCheck.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TE_ASAN 1
#endif
#endif

#ifdef TE_ASAN
#include <dlfcn.h>
#include <link.h>
#include <string>
#include <vector>
#endif

namespace te::platform {

void pinGlDriversForLeakCheck() {
#ifdef TE_ASAN
    std::vector<std::string> drivers;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* out) {
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            if (name.find("_dri.so") != std::string::npos ||
                name.find("libgallium") != std::string::npos)
                static_cast<std::vector<std::string>*>(out)->push_back(name);
            return 0;
        },
        &drivers);
    // RTLD_NOLOAD: only promote the flags of what is loaded; the handle's
    // reference is deliberately kept.
    for (const auto& d : drivers)
        (void)dlopen(d.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

} // namespace te::platform
