// te_web_truth: the synthetic scene's ground truth for the browser tests —
// what the desktop build renders for a configuration, as JSON on stdout:
//   {"width":1280,"height":720,"frame":0,"markers":[{"id":0,"corners":[[x,y],...x4]}]}
// Optionally writes that frame's pixels (--png raw.png), the image the
// fake camera file is made from.
//   te_web_truth configs/shadow.plf input.synthetic.trajectory.mode=static --frame 0
#include <Demos.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <vector>

int main(int argc, char** argv) {
    try {
        std::vector<std::filesystem::path> configs;
        std::vector<std::string> overrides;
        long frameIndex = 0;
        std::string png;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--frame" && i + 1 < argc)
                frameIndex = std::stol(argv[++i]);
            else if (a == "--png" && i + 1 < argc)
                png = argv[++i];
            else if (a.find('=') != std::string::npos)
                overrides.push_back(a);
            else
                configs.emplace_back(a);
        }
        // The schema `thirdeye run` uses for these files.
        const te::Schema schema = te::demos::schemaOf(te::demos::demoNamedIn(configs, overrides));
        const te::ParameterList pl = te::loadConfiguration(schema, configs, overrides);
        te::InputOptions in = te::inputOptions(pl);
        if (in.mode != te::InputOptions::Mode::Synthetic)
            throw te::Error("te_web_truth: input.mode must be synthetic");
        auto source = te::makeFrameSource(in);
        te::Frame frame;
        for (long i = 0; i <= frameIndex; ++i)
            if (!source->read(frame))
                throw te::Error("te_web_truth: the source ended before frame " +
                                std::to_string(frameIndex));
        if (!frame.truth)
            throw te::Error("te_web_truth: the frame has no ground truth");
        nlohmann::json markers = nlohmann::json::array();
        for (const auto& m : frame.truth->markers) {
            if (!m.fullyVisible)
                continue;
            nlohmann::json corners = nlohmann::json::array();
            for (const auto& c : m.corners)
                corners.push_back({c.x, c.y});
            markers.push_back({{"id", m.id}, {"corners", corners}});
        }
        if (!png.empty()) {
            te::Frame bgr;
            te::convertFrame(frame, te::PixelFormat::BGR, bgr);
            if (!cv::imwrite(png, bgr.pixels))
                throw te::Error("te_web_truth: cannot write '" + png + "'");
        }
        std::cout << nlohmann::json{{"width", frame.size.width},
                                    {"height", frame.size.height},
                                    {"frame", frameIndex},
                                    {"markers", markers}}
                         .dump()
                  << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
