#include <algorithm>
#include <cctype>
#include <glob.h>
#include <system_error>
#include <thirdeye/calib/ImageList.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {
namespace {

bool isImageName(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    static const char* exts[] = {".jpg",  ".jpeg", ".png", ".bmp", ".tif",
                                 ".tiff", ".webp", ".pgm", ".ppm", ".pnm"};
    return std::any_of(std::begin(exts), std::end(exts), [&](const char* x) { return e == x; });
}

bool hasWildcard(const std::string& s) {
    return s.find_first_of("*?[") != std::string::npos;
}

} // namespace

std::vector<std::filesystem::path> listImages(const std::vector<std::string>& specs) {
    namespace fs = std::filesystem;
    std::vector<fs::path> out;
    for (const auto& spec : specs) {
        std::error_code ec;
        if (fs::is_directory(spec, ec)) {
            std::vector<fs::path> found;
            for (const auto& entry : fs::directory_iterator(spec, ec))
                if (entry.is_regular_file(ec) && isImageName(entry.path()))
                    found.push_back(entry.path());
            std::sort(found.begin(), found.end());
            out.insert(out.end(), found.begin(), found.end());
        } else if (fs::exists(spec, ec)) {
            out.emplace_back(spec);
        } else if (hasWildcard(spec)) {
            glob_t g{};
            if (::glob(spec.c_str(), 0, nullptr, &g) == 0) {
                std::vector<fs::path> found;
                for (std::size_t i = 0; i < g.gl_pathc; ++i) {
                    const fs::path p = g.gl_pathv[i];
                    if (fs::is_regular_file(p, ec) && isImageName(p))
                        found.push_back(p);
                }
                std::sort(found.begin(), found.end());
                out.insert(out.end(), found.begin(), found.end());
            }
            globfree(&g);
        } else {
            throw Error("image '" + spec + "': no such file or folder");
        }
    }
    if (out.empty()) {
        std::string list;
        for (const auto& s : specs)
            list += (list.empty() ? "'" : ", '") + s + "'";
        throw Error("no images found" + (list.empty() ? std::string() : " in " + list) +
                    "; give image files, a folder of images or a quoted glob such as "
                    "'calib/*.jpg' (or --video FILE, --camera INDEX)");
    }
    return out;
}

} // namespace te
