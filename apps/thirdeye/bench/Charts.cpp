// The two SVG charts, drawn by hand: plain shapes and text, readable
// without any script or font beyond sans-serif.
#include <algorithm>
#include <bench/Report.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace te::bench {

namespace {

const char* const kCaseColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
const char* const kStageColours[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                     "#edc948", "#b07aa1", "#ff9da7", "#9c755f"};

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

// A round step giving about `n` ticks up to `max`.
double niceStep(double max, int n) {
    const double raw = max / n;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * p)
            return m * p;
    return 10 * p;
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else
            o += c;
    }
    return o;
}

void header(std::ostringstream& o, int w, int h, const std::string& title) {
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" viewBox=\"0 0 " << w << " " << h << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << w / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">"
      << escape(title) << "</text>\n";
}

// Y axis with grid lines from 0 to `max`, plot area [x0, x1] x [y0 (top), y1 (bottom)].
double yAxis(std::ostringstream& o, double max, int x0, int x1, int y0, int y1,
             const std::string& label) {
    const double step = niceStep(max > 0 ? max : 1, 5);
    const double top = std::ceil((max > 0 ? max : 1) / step) * step;
    for (double v = 0; v <= top + step * 0.01; v += step) {
        const double y = y1 - (y1 - y0) * v / top;
        o << "<line x1=\"" << x0 << "\" x2=\"" << x1 << "\" y1=\"" << fmt(y) << "\" y2=\"" << fmt(y)
          << "\" stroke=\"#ddd\"/>\n"
          << "<text x=\"" << x0 - 6 << "\" y=\"" << fmt(y + 4) << "\" text-anchor=\"end\">"
          << (step < 1 ? fmt(v) : std::to_string(static_cast<long long>(std::lround(v))))
          << "</text>\n";
    }
    o << "<text transform=\"translate(" << x0 - 44 << "," << (y0 + y1) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape(label) << "</text>\n"
      << "<line x1=\"" << x0 << "\" x2=\"" << x0 << "\" y1=\"" << y0 << "\" y2=\"" << y1
      << "\" stroke=\"black\"/>\n<line x1=\"" << x0 << "\" x2=\"" << x1 << "\" y1=\"" << y1
      << "\" y2=\"" << y1 << "\" stroke=\"black\"/>\n";
    return top;
}

std::string machineLine(const nlohmann::json& r) {
    const auto& m = r["machine"];
    const auto& s = r["settings"];
    return m["cpu"].get<std::string>() + ", " + std::to_string(m["cores"].get<int>()) + " cores; " +
           m["gl"]["renderer"].get<std::string>() + "; " + std::to_string(s["size"][0].get<int>()) +
           "x" + std::to_string(s["size"][1].get<int>());
}

} // namespace

std::string fpsChartSvg(const nlohmann::json& r) {
    const int w = 720, h = 440, x0 = 70, x1 = 540, y0 = 40, y1 = 380;
    std::ostringstream o;
    header(o, w, h, "Frames per second against the number of objects");
    struct Series {
        std::string name;
        std::vector<std::pair<double, double>> points; // objects, fps
        bool dashed;
    };
    std::vector<Series> series;
    double maxFps = 0, minN = 1e9, maxN = 0;
    for (const auto& run : r["runs"]) {
        const bool pipelined = run["mode"] == "pipelined";
        const std::string name = run["case"].get<std::string>() + (pipelined ? " (pipelined)" : "");
        auto it = std::find_if(series.begin(), series.end(),
                               [&](const Series& s) { return s.name == name; });
        if (it == series.end()) {
            series.push_back({name, {}, pipelined});
            it = series.end() - 1;
        }
        const double n = run["objects"].get<double>(), fps = run["fps"].get<double>();
        it->points.emplace_back(n, fps);
        maxFps = std::max(maxFps, fps);
        minN = std::min(minN, n);
        maxN = std::max(maxN, n);
    }
    const double top = yAxis(o, maxFps * 1.05, x0, x1, y0, y1, "frames per second");
    double lx0 = std::log10(std::max(minN, 1.0)), lx1 = std::log10(std::max(maxN, 1.0));
    if (lx1 - lx0 < 1e-9) {
        lx0 -= 0.5;
        lx1 += 0.5;
    }
    auto px = [&](double n) {
        return x0 + 20 + (x1 - x0 - 40) * (std::log10(n) - lx0) / (lx1 - lx0);
    };
    auto py = [&](double fps) { return y1 - (y1 - y0) * fps / top; };
    std::vector<double> ticks;
    for (const auto& s : series)
        for (const auto& p : s.points)
            if (std::find(ticks.begin(), ticks.end(), p.first) == ticks.end())
                ticks.push_back(p.first);
    for (double n : ticks)
        o << "<line x1=\"" << fmt(px(n)) << "\" x2=\"" << fmt(px(n)) << "\" y1=\"" << y1
          << "\" y2=\"" << y1 + 5 << "\" stroke=\"black\"/>\n<text x=\"" << fmt(px(n)) << "\" y=\""
          << y1 + 18 << "\" text-anchor=\"middle\">" << static_cast<long long>(n) << "</text>\n";
    o << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y1 + 36
      << "\" text-anchor=\"middle\">objects rendered (log scale)</text>\n";
    int k = 0;
    for (auto& s : series) {
        std::sort(s.points.begin(), s.points.end());
        const char* colour = kCaseColours[std::min(k, 2)];
        if (s.name.rfind("streaming", 0) == 0)
            colour = kCaseColours[2];
        else if (s.name.rfind("tracking", 0) == 0)
            colour = kCaseColours[1];
        else if (s.name.rfind("still", 0) == 0)
            colour = kCaseColours[0];
        o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
        for (const auto& p : s.points)
            o << fmt(px(p.first)) << "," << fmt(py(p.second)) << " ";
        o << "\"/>\n";
        for (const auto& p : s.points)
            o << "<circle cx=\"" << fmt(px(p.first)) << "\" cy=\"" << fmt(py(p.second))
              << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
        const int ly = y0 + 10 + 20 * k;
        o << "<line x1=\"" << x1 + 15 << "\" x2=\"" << x1 + 45 << "\" y1=\"" << ly << "\" y2=\""
          << ly << "\" stroke=\"" << colour << "\" stroke-width=\"2\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n<text x=\"" << x1 + 50
          << "\" y=\"" << ly + 4 << "\">" << escape(s.name) << "</text>\n";
        ++k;
    }
    o << "<text x=\"" << w / 2 << "\" y=\"" << h - 8 << "\" text-anchor=\"middle\" fill=\"#555\">"
      << escape(machineLine(r)) << "</text>\n</svg>\n";
    return o.str();
}

std::string stagesChartSvg(const nlohmann::json& r) {
    std::vector<const nlohmann::json*> bars;
    for (const auto& run : r["runs"])
        if (run["mode"] == "sequential")
            bars.push_back(&run);
    const auto& stages = reportedStages();
    double maxMs = 0;
    for (const auto* b : bars) {
        double sum = 0;
        for (const auto& st : stages)
            if ((*b)["stages"].contains(st))
                sum += (*b)["stages"][st]["median_ms"].get<double>();
        maxMs = std::max(maxMs, sum);
    }
    const int barW = 34, gap = 16;
    const int x0 = 70, plotW = std::max(360, static_cast<int>(bars.size()) * (barW + gap) + gap);
    const int x1 = x0 + plotW, y0 = 40, y1 = 380, w = x1 + 170, h = 460;
    std::ostringstream o;
    header(o, w, h, "Median time per stage and frame (sequential loop)");
    const double top = yAxis(o, maxMs * 1.05, x0, x1, y0, y1, "milliseconds per frame");
    std::string lastCase;
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const auto& b = *bars[i];
        const int bx = x0 + gap + static_cast<int>(i) * (barW + gap);
        double acc = 0;
        for (std::size_t s = 0; s < stages.size(); ++s) {
            if (!b["stages"].contains(stages[s]))
                continue;
            const double ms = b["stages"][stages[s]]["median_ms"].get<double>();
            const double ya = y1 - (y1 - y0) * (acc + ms) / top, yb = y1 - (y1 - y0) * acc / top;
            o << "<rect x=\"" << bx << "\" y=\"" << fmt(ya) << "\" width=\"" << barW
              << "\" height=\"" << fmt(std::max(0.0, yb - ya)) << "\" fill=\""
              << kStageColours[s % 9] << "\"><title>" << escape(stages[s]) << ": " << fmt(ms)
              << " ms</title></rect>\n";
            acc += ms;
        }
        o << "<text x=\"" << bx + barW / 2 << "\" y=\"" << y1 + 16 << "\" text-anchor=\"middle\">"
          << b["objects"].get<int>() << "</text>\n";
        const std::string c = b["case"].get<std::string>();
        if (c != lastCase) {
            o << "<text x=\"" << bx << "\" y=\"" << y1 + 34 << "\">" << escape(c) << "</text>\n";
            lastCase = c;
        }
    }
    o << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y1 + 54
      << "\" text-anchor=\"middle\">case and objects rendered</text>\n";
    for (std::size_t s = 0; s < stages.size(); ++s) {
        const std::size_t k = stages.size() - 1 - s; // legend top-down like the stack
        const int ly = y0 + 10 + 20 * static_cast<int>(s);
        o << "<rect x=\"" << x1 + 15 << "\" y=\"" << ly - 9
          << "\" width=\"14\" height=\"14\" fill=\"" << kStageColours[k % 9] << "\"/>\n<text x=\""
          << x1 + 35 << "\" y=\"" << ly + 3 << "\">" << escape(stages[k]) << "</text>\n";
    }
    o << "<text x=\"" << w / 2 << "\" y=\"" << h - 8 << "\" text-anchor=\"middle\" fill=\"#555\">"
      << escape(machineLine(r)) << "</text>\n</svg>\n";
    return o.str();
}

} // namespace te::bench
