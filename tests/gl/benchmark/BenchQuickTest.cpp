// `thirdeye bench --quick`: runs, writes its four files, and every figure
// in the JSON is positive and finite: every case, object count and stage.
// No speed is asserted.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
    auto d = fs::temp_directory_path() / ("thirdeye-bench-" + std::to_string(::getpid()) + name);
    fs::remove_all(d);
    return d;
}

int run(const std::string& args, std::string* err = nullptr) {
    const fs::path log = tempDir("-log.txt");
    const std::string cmd = std::string(THIRDEYE_CLI) + " " + args + " 2>" + log.string();
    const int rc = std::system(cmd.c_str());
    if (err) {
        std::ifstream in(log);
        std::stringstream s;
        s << in.rdbuf();
        *err = s.str();
    }
    fs::remove(log);
    return rc;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Every floating-point number is a measurement: positive and finite.
// Integers are counts: non-negative.
void checkFigures(const nlohmann::json& j, const std::string& path, int& checked) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items())
            if (path + "." + k != ".settings") // what was asked for, not measured
                checkFigures(v, path + "." + k, checked);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            checkFigures(j[i], path + "[" + std::to_string(i) + "]", checked);
    } else if (j.is_number_float()) {
        const double v = j.get<double>();
        EXPECT_TRUE(std::isfinite(v) && v > 0) << path << " = " << v;
        ++checked;
    } else if (j.is_number_integer()) {
        EXPECT_GE(j.get<long long>(), 0) << path;
    }
}

} // namespace

TEST(BenchQuick, WritesEveryFigure) {
    const fs::path out = tempDir("-quick");
    ASSERT_EQ(run("bench --quick --out " + out.string()), 0);
    for (const char* f : {"bench.json", "bench.md", "bench-fps.svg", "bench-stages.svg"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();

    const nlohmann::json r = nlohmann::json::parse(slurp(out / "bench.json"));
    for (const char* k :
         {"machine", "settings", "runs", "pipelining", "conversion", "tracking", "memory"})
        EXPECT_TRUE(r.contains(k)) << k;
    for (const char* k : {"cpu", "cores", "gl", "build_type", "git_revision"})
        EXPECT_TRUE(r["machine"].contains(k)) << k;
    for (const char* k : {"vendor", "renderer", "version"})
        EXPECT_FALSE(r["machine"]["gl"][k].get<std::string>().empty()) << k;

    // 3 cases x 4 counts, plus the pipelined streaming runs: each exactly once.
    ASSERT_EQ(r["runs"].size(), 16u);
    std::set<std::string> combos;
    for (const auto& run : r["runs"])
        combos.insert(run["case"].get<std::string>() + "/" +
                      std::to_string(run["objects"].get<int>()) + "/" +
                      run["mode"].get<std::string>());
    std::set<std::string> expected;
    for (int n : {1, 10, 100, 1000}) {
        for (const char* c : {"still", "tracking", "streaming"})
            expected.insert(std::string(c) + "/" + std::to_string(n) + "/sequential");
        expected.insert("streaming/" + std::to_string(n) + "/pipelined");
    }
    EXPECT_EQ(combos, expected);
    for (const auto& run : r["runs"]) {
        SCOPED_TRACE(run.dump());
        EXPECT_GT(run["frames"].get<int>(), 0);
        for (const char* k : {"seconds", "fps"})
            EXPECT_TRUE(run[k].is_number() && std::isfinite(run[k].get<double>()) &&
                        run[k].get<double>() > 0)
                << k;
        const auto& st = run["stages"];
        for (const char* k : {"background", "shadow pass", "main pass", "readback", "frame"})
            EXPECT_TRUE(st.contains(k)) << k;
        const std::string c = run["case"];
        if (c != "still") {
            EXPECT_TRUE(st.contains("tracking"));
        }
        if (c == "streaming") {
            EXPECT_TRUE(st.contains("input"));
            EXPECT_TRUE(st.contains("upload"));
        } else {
            EXPECT_FALSE(st.contains("input")); // no new frames after the first
        }
        for (const auto& [name, s] : st.items()) {
            // Every stage's figures: present, finite, positive; one sample per frame at least.
            for (const char* k : {"median_ms", "p95_ms", "mean_ms"}) {
                ASSERT_TRUE(s.contains(k) && s[k].is_number()) << name << " " << k;
                const double v = s[k].get<double>();
                EXPECT_TRUE(std::isfinite(v) && v > 0) << name << " " << k << " = " << v;
            }
            EXPECT_GT(s["samples"].get<long long>(), 0) << name;
        }
    }
    EXPECT_EQ(r["pipelining"].size(), 4u);
    EXPECT_EQ(r["conversion"]["results"].size(), 5u);
    EXPECT_EQ(r["tracking"]["settings"].size(), 4u);
    EXPECT_GT(r["memory"]["rss_start_kib"].get<long long>(), 0);

    int checked = 0;
    checkFigures(r, "", checked);
    EXPECT_GT(checked, 100);

    const std::string svg = slurp(out / "bench-fps.svg");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(slurp(out / "bench.md").find("| streaming | 1000 | pipelined |"), std::string::npos);
    fs::remove_all(out);
}

TEST(BenchQuick, BadOptionsNameTheOption) {
    std::string err;
    const fs::path bad = tempDir("-bad");
    EXPECT_NE(run("bench --quick --objects 1,zero --out " + bad.string(), &err), 0);
    EXPECT_NE(err.find("--objects: 'zero'"), std::string::npos) << err;
    EXPECT_NE(run("bench --quick --case fast", &err), 0);
    EXPECT_NE(err.find("--case: unknown case 'fast'"), std::string::npos) << err;
    EXPECT_NE(run("bench --quick --size 12", &err), 0);
    EXPECT_NE(err.find("--size: '12'"), std::string::npos) << err;
    // An unwritable folder fails before the run, and leaves nothing behind.
    EXPECT_NE(run("bench --quick --out /dev/null/bench", &err), 0);
    EXPECT_NE(err.find("--out: cannot write"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(bad)); // bad options fail before anything is written
}
