#include <algorithm>
#include <bench/BenchRunner.hpp>
#include <bench/SystemInfo.hpp>
#include <cmath>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>

namespace te::bench {

namespace {

struct Run {
    BenchCase benchCase;
    int objects;
    bool pipelined;
};

std::string label(const Run& r) {
    return std::string(toString(r.benchCase)) + ", " + std::to_string(r.objects) +
           (r.objects == 1 ? " object" : " objects") + (r.pipelined ? ", pipelined" : "");
}

nlohmann::json stageJson(const Stats::Summary& s) {
    return {{"median_ms", s.median}, {"p95_ms", s.p95}, {"mean_ms", s.mean}, {"samples", s.count}};
}

class Runner {
public:
    explicit Runner(const BenchOptions& o) : m_o(o) {
        for (BenchCase c : o.cases)
            for (int n : o.objects) {
                m_runs.push_back({c, n, false});
                if (c == BenchCase::Streaming && o.pipeline)
                    m_runs.push_back({c, n, true});
            }
    }

    nlohmann::json run(nlohmann::json& gl, std::string& source) {
        nlohmann::json runs = nlohmann::json::array();
        for (std::size_t i = 0; i < m_runs.size(); ++i) {
            m_index = i;
            runs.push_back(one(m_runs[i], gl, source));
        }
        return runs;
    }

private:
    double framesPerRun() const { return m_o.warmup + std::max(m_o.frames, 1); }

    void progress(int frame, const Run& r) {
        if (!m_o.progress)
            return;
        double within = framesPerRun() > 0 ? frame / framesPerRun() : 1.0;
        if (m_o.seconds > 0 && m_measureStart > 0)
            within = std::max(within, (m_o.warmup + (nowSeconds() - m_measureStart) / m_o.seconds *
                                                        std::max(m_o.frames, 1)) /
                                          framesPerRun());
        within = std::min(within, 1.0);
        m_o.progress((static_cast<double>(m_index) + within) / static_cast<double>(m_runs.size()),
                     label(r));
    }

    nlohmann::json one(const Run& r, nlohmann::json& gl, std::string& source) {
        BenchApp app(r.benchCase, r.objects);
        for (const auto& f : m_o.configFiles)
            app.addConfigFile(f);
        for (const auto& s : m_o.overrides)
            app.addOverride(s);
        // What every run needs, after the user's settings.
        app.addOverride("app.printstats=false");
        app.addOverride("app.frames=0");
        app.addOverride(std::string("app.pipeline=") + (r.pipelined ? "true" : "false"));
        app.addOverride("input.size.width=" + std::to_string(m_o.size.width));
        app.addOverride("input.size.height=" + std::to_string(m_o.size.height));
        if (m_o.headless)
            app.addOverride("screen.mode=headless");
        else
            app.addOverride("screen.vsync=false"); // the display's rate is not what is measured
        app.setup();
        if (gl.is_null()) {
            const GlInfo& info = app.context().info();
            gl = {{"vendor", info.vendor},
                  {"renderer", info.renderer},
                  {"version", info.version},
                  {"platform", info.platform}};
            source = app.input().info().name;
        }
        const auto readback = app.stats().stage("readback");
        const auto frameStage = app.stats().stage("frame");
        const std::int64_t total =
            m_o.frames > 0 ? m_o.warmup + m_o.frames : std::numeric_limits<std::int64_t>::max();
        std::int64_t measured = 0;
        std::size_t markerSum = 0;
        std::int64_t rssWarm = 0, rssMid = 0;
        m_measureStart = 0;
        double measureEnd = 0;
        for (std::int64_t i = 0; i < total; ++i) {
            if (i == m_o.warmup) {
                app.stats().clear();
                rssWarm = residentKiB();
                m_measureStart = nowSeconds();
            }
            const double t0 = nowSeconds();
            if (!app.step())
                break;
            {
                ScopedTimer t(app.stats(), readback);
                app.lastOutput();
            }
            const double t1 = nowSeconds();
            app.stats().add(frameStage, (t1 - t0) * 1e3);
            if (i == 0 && r.benchCase != BenchCase::Streaming)
                app.setPaused(true); // App reads no more frames: the still cases
            if (m_o.frames > 1 && i == m_o.warmup + m_o.frames / 2)
                rssMid = residentKiB(); // with the end: growth late in the run, not settling
            if (i >= m_o.warmup) {
                ++measured;
                markerSum += app.markersFound();
                measureEnd = t1;
            }
            progress(static_cast<int>(i + 1), r);
            if (m_o.seconds > 0 && m_measureStart > 0 && t1 - m_measureStart >= m_o.seconds)
                break;
        }
        const std::int64_t rssEnd = residentKiB();
        nlohmann::json stages = nlohmann::json::object();
        const auto summary = app.stats().summary();
        for (const std::string& name : App::pipelineStages())
            for (const auto& s : summary)
                if (s.name == name && s.count > 0)
                    stages[name] = stageJson(s);
        app.finish();
        if (measured == 0)
            throw Error("bench: " + label(r) + ": the input ended before any frame was measured (" +
                        std::to_string(m_o.warmup) +
                        " warm-up frames; lower --warmup or use a "
                        "longer input)");
        const double seconds = measureEnd - m_measureStart;
        return {
            {"case", toString(r.benchCase)},
            {"objects", r.objects},
            {"mode", r.pipelined ? "pipelined" : "sequential"},
            {"frames", measured},
            {"seconds", seconds},
            {"fps", seconds > 0 ? static_cast<double>(measured) / seconds : 0.0},
            {"markers_per_frame", static_cast<double>(markerSum) / static_cast<double>(measured)},
            // Growth over the measured frames: the steady state should not grow.
            {"rss_after_warmup_kib", rssWarm},
            {"rss_halfway_kib", rssMid},
            {"rss_end_kib", rssEnd},
            {"stages", stages}};
    }

    const BenchOptions& m_o;
    std::vector<Run> m_runs;
    std::size_t m_index = 0;
    double m_measureStart = 0;
};

// Sequential against pipelined streaming fps, per object count.
nlohmann::json pipelining(const nlohmann::json& runs) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& seq : runs) {
        if (seq["case"] != "streaming" || seq["mode"] != "sequential")
            continue;
        for (const auto& pip : runs)
            if (pip["case"] == "streaming" && pip["mode"] == "pipelined" &&
                pip["objects"] == seq["objects"]) {
                const double a = seq["fps"], b = pip["fps"];
                out.push_back({{"objects", seq["objects"]},
                               {"sequential_fps", a},
                               {"pipelined_fps", b},
                               {"ratio", a > 0 ? b / a : 0.0}});
            }
    }
    return out;
}

} // namespace

nlohmann::json runBenchmark(const BenchOptions& o) {
    if (o.objects.empty() || o.cases.empty())
        throw Error("bench: nothing to run (no cases or no object counts)");
    for (int n : o.objects)
        if (n < 1)
            throw Error("--objects: counts must be at least 1 (got " + std::to_string(n) + ")");
    nlohmann::json doc;
    doc["format"] = "thirdeye-bench 1";
    const std::int64_t rssStart = residentKiB();
    nlohmann::json gl;
    std::string source;
    Runner runner(o);
    const double t0 = nowSeconds();
    nlohmann::json runs = runner.run(gl, source);
    doc["machine"] = {
        {"cpu", cpuModel()},         {"cores", coreCount()},          {"gl", gl},
        {"build_type", buildType()}, {"git_revision", gitRevision()}, {"compiler", compiler()},
        {"opencv", CV_VERSION}};
    nlohmann::json cases = nlohmann::json::array();
    for (BenchCase c : o.cases)
        cases.push_back(toString(c));
    doc["settings"] = {{"size", {o.size.width, o.size.height}},
                       {"cases", cases},
                       {"objects", o.objects},
                       {"frames", o.frames},
                       {"seconds", o.seconds},
                       {"warmup", o.warmup},
                       {"headless", o.headless},
                       {"quick", o.quick},
                       {"input", source},
                       {"overrides", o.overrides}};
    doc["runs"] = runs;
    doc["pipelining"] = pipelining(runs);
    if (o.conversion) {
        if (o.progress)
            o.progress(1.0, "colour conversion");
        doc["conversion"] = conversionBenchmark(o.size, o.comparisonFrames);
    }
    if (o.tracking) {
        if (o.progress)
            o.progress(1.0, "tracking backends");
        doc["tracking"] = trackingBenchmark(o.size, o.comparisonFrames);
    }
    doc["memory"] = {{"rss_start_kib", rssStart}, {"rss_end_kib", residentKiB()}};
    doc["total_seconds"] = nowSeconds() - t0;
    return doc;
}

} // namespace te::bench
