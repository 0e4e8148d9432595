#include <algorithm>
#include <thirdeye/app/AppArguments.hpp>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

namespace {

std::string lowerExtension(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

} // namespace

std::vector<std::string> AppArguments::allOverrides() const {
    std::vector<std::string> out = overrides;
    if (frames)
        out.push_back("app.frames=" + std::to_string(*frames));
    if (headless)
        out.push_back("screen.mode=headless");
    if (output) {
        const std::string path = output->string();
        const std::string ext = lowerExtension(*output);
        // Quoted: paths may hold characters .plf gives a meaning to.
        const auto quoted = [&] { return plfQuote(path); };
        if (ext == ".mp4" || ext == ".avi" || ext == ".mkv" || ext == ".mov" || ext == ".y4m")
            out.push_back("output.video=" + quoted());
        else if ((ext == ".png" || ext == ".jpg") && path.find('%') != std::string::npos)
            out.push_back("output.images=" + quoted());
        else if (ext == ".png" || ext == ".jpg")
            out.push_back("output.still=" + quoted());
        else
            throw Error(
                "--output '" + path +
                "': unknown kind of file; use .mp4, .avi, .mkv or .mov for a video (.y4m for "
                "uncompressed YUV4MPEG2), .png "
                "for a still of the last frame, or a pattern with %d (frame_%04d.png) for "
                "a PNG sequence");
    }
    return out;
}

} // namespace te
