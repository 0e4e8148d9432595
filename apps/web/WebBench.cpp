#include "WebBench.hpp"

#include "TrackingThreads.hpp"

#include <bench/BenchApp.hpp>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/platform/WebPage.hpp>
#include <vector>

namespace te::web {

namespace {

struct Run {
    BenchCase benchCase;
    int objects;
    bool pipelined;
};

struct Spec {
    std::vector<BenchCase> cases{BenchCase::Still, BenchCase::Tracking, BenchCase::Streaming};
    std::vector<int> objects{1, 10, 100};
    // V8 runs wasm first as baseline code and optimises hot functions while
    // the page runs: tracking in the first frames took up to 1.5x its steady
    // time (bench/web/tracking-ratio.mjs, docs/web.md), so warm up longer
    // than `thirdeye bench` does.
    int frames = 60, warmup = 30, width = 1280, height = 720;
    std::string pixelFormat; // input.pixelformat; empty: the configuration's
};

int positive(const std::string& key, const std::string& v) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end || n < 1 || n > 100000)
        throw Error("bench: " + key + " = '" + v + "': give a whole number from 1 to 100000");
    return static_cast<int>(n);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, sep);)
        if (!item.empty())
            out.push_back(item);
    return out;
}

Spec parseSpec(const std::string& text) {
    Spec s;
    for (const std::string& kv : split(text, '&')) {
        const auto eq = kv.find('=');
        const std::string key = kv.substr(0, eq);
        const std::string value = eq == std::string::npos ? "" : kv.substr(eq + 1);
        if (key == "cases") {
            s.cases.clear();
            for (const auto& c : split(value, ','))
                s.cases.push_back(benchCaseFromString(c));
        } else if (key == "objects") {
            s.objects.clear();
            for (const auto& n : split(value, ','))
                s.objects.push_back(positive(key, n));
        } else if (key == "frames") {
            s.frames = positive(key, value);
        } else if (key == "warmup") {
            s.warmup = value == "0" ? 0 : positive(key, value);
        } else if (key == "width") {
            s.width = positive(key, value);
        } else if (key == "height") {
            s.height = positive(key, value);
        } else if (key == "pixelformat") {
            s.pixelFormat = value; // checked as input.pixelformat when the run starts
        } else if (key != "quick" && !key.empty()) {
            throw Error("bench: unknown setting '" + key +
                        "'; use cases, objects, frames, warmup, width, height, pixelformat");
        }
    }
    if (s.cases.empty() || s.objects.empty())
        throw Error("bench: nothing to run (no cases or no object counts)");
    return s;
}

std::string label(const Run& r) {
    return std::string(toString(r.benchCase)) + ", " + std::to_string(r.objects) +
           (r.objects == 1 ? " object" : " objects") + (r.pipelined ? ", pipelined" : "");
}

// One run after another, a frame per animation callback.
class Bench {
public:
    explicit Bench(Spec spec) : m_spec(std::move(spec)) {
        for (BenchCase c : m_spec.cases)
            for (int n : m_spec.objects) {
                m_runs.push_back({c, n, false});
#if defined(__EMSCRIPTEN_PTHREADS__)
                if (c == BenchCase::Streaming)
                    m_runs.push_back({c, n, true});
#endif
            }
        m_json << "{\"format\":\"thirdeye-bench 1\",\"platform\":\"browser\",\"variant\":\""
#if defined(__EMSCRIPTEN_PTHREADS__)
               << "simd-mt"
#else
               << "plain"
#endif
               << "\",\"size\":[" << m_spec.width << ',' << m_spec.height << "],\"runs\":[";
    }

    // False when everything ran (the result was reported).
    bool frame() {
        if (!m_app && !start())
            return false;
        const Run& r = m_runs[m_index];
        if (m_frame == m_spec.warmup) {
            m_app->stats().clear();
            m_measureStart = nowSeconds();
        }
        const double t0 = nowSeconds();
        const bool more = m_app->step();
        if (more) {
            {
                ScopedTimer t(m_app->stats(), m_readback);
                m_app->lastOutput();
            }
            m_app->stats().add(m_frameStage, (nowSeconds() - t0) * 1e3);
            if (m_frame == 0 && r.benchCase != BenchCase::Streaming)
                m_app->setPaused(true);
            if (m_frame >= m_spec.warmup) {
                ++m_measured;
                m_markers += m_app->markersFound();
                m_measureEnd = nowSeconds();
            }
            ++m_frame;
        }
        if (!more || m_frame >= m_spec.warmup + m_spec.frames)
            endRun();
        return true;
    }

private:
    bool start() {
        if (m_index >= m_runs.size()) {
            m_json << "]}";
            webReportResult(m_json.str());
            webReportStatus("bench: done");
            return false;
        }
        const Run& r = m_runs[m_index];
        webReportStatus("bench: run " + std::to_string(m_index + 1) + " of " +
                        std::to_string(m_runs.size()) + ": " + label(r));
        m_app = std::make_unique<BenchApp>(r.benchCase, r.objects);
        m_app->addOverride("app.printstats=false");
        m_app->addOverride("app.frames=0");
        m_app->addOverride(std::string("app.pipeline=") + (r.pipelined ? "true" : "false"));
        m_app->addOverride("input.size.width=" + std::to_string(m_spec.width));
        m_app->addOverride("input.size.height=" + std::to_string(m_spec.height));
        if (!m_spec.pixelFormat.empty())
            m_app->addOverride("input.pixelformat=" + m_spec.pixelFormat);
        web::setTrackingThreads(false); // setup() tracks the first frame here
        m_app->setup();
        web::setTrackingThreads(r.pipelined);
        m_readback = m_app->stats().stage("readback");
        m_frameStage = m_app->stats().stage("frame");
        m_frame = m_measured = 0;
        m_markers = 0;
        m_measureStart = m_measureEnd = 0;
        return true;
    }

    void endRun() {
        const Run& r = m_runs[m_index];
        const double seconds = m_measureEnd - m_measureStart;
        m_json << (m_index ? "," : "") << "{\"case\":\"" << toString(r.benchCase)
               << "\",\"objects\":" << r.objects << ",\"mode\":\""
               << (r.pipelined ? "pipelined" : "sequential") << "\",\"frames\":" << m_measured
               << ",\"seconds\":" << seconds
               << ",\"fps\":" << (seconds > 0 ? static_cast<double>(m_measured) / seconds : 0.0)
               << ",\"markers_per_frame\":"
               << (m_measured ? static_cast<double>(m_markers) / static_cast<double>(m_measured)
                              : 0.0)
               << ",\"stages\":{";
        bool first = true;
        const auto summary = m_app->stats().summary();
        for (const std::string& name : App::pipelineStages())
            for (const auto& s : summary)
                if (s.name == name && s.count > 0) {
                    m_json << (first ? "" : ",") << '"' << name << "\":{\"median_ms\":" << s.median
                           << ",\"p95_ms\":" << s.p95 << ",\"mean_ms\":" << s.mean
                           << ",\"samples\":" << s.count << '}';
                    first = false;
                }
        m_json << "}}";
        m_app->finish();
        m_app.reset();
        ++m_index;
    }

    Spec m_spec;
    std::vector<Run> m_runs;
    std::size_t m_index = 0;
    std::unique_ptr<BenchApp> m_app;
    Stats::StageId m_readback{}, m_frameStage{};
    int m_frame = 0;
    std::int64_t m_measured = 0;
    std::size_t m_markers = 0;
    double m_measureStart = 0, m_measureEnd = 0;
    std::ostringstream m_json;
};

} // namespace

void runBench(const std::string& spec) {
    auto bench = std::make_shared<Bench>(parseSpec(spec));
    webRunMainLoop([bench] {
        try {
            return bench->frame();
        } catch (const Error& e) {
            webReportError(e.what());
            return false;
        }
    });
}

} // namespace te::web
