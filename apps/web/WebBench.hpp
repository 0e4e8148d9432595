// The browser benchmark (bench.html): the `thirdeye bench` cases — still,
// tracking, streaming (sequential, and pipelined in the threaded variant) ×
// object counts — with apps/thirdeye/bench's BenchApp on the synthetic
// input, one run after another from the animation loop (the page stays
// responsive and shows progress). The result is one JSON document with the
// per-stage times of every run, handed to the page (webReportResult).
//
//   te::web::runBench("objects=1,10,100&frames=60&width=1280&height=720");
#pragma once

#include <string>

namespace te::web {

/// Starts the runs `spec` asks for (keys: cases, objects, frames, warmup,
/// width, height, separated by '&'); returns at once. Throws te::Error for a
/// bad spec.
void runBench(const std::string& spec);

} // namespace te::web
