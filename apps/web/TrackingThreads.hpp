// How many threads OpenCV may use in the browser build. On the browser's
// main thread OpenCV's parallel_for_ cannot block while its workers run
// (Atomics.wait is not allowed there), so it busy-waits: tracking a 1280x720
// frame took 15-20 ms with the default pool and 12 ms with one thread
// (docs/web.md). On the pipeline's pthread the pool blocks properly and helps.
#pragma once

#include <opencv2/core/utility.hpp>

namespace te::web {

/// One OpenCV thread when tracking runs on the page's thread; the default
/// pool when it runs on the pipeline's pthread (`pipelined`).
inline void setTrackingThreads(bool pipelined) {
    cv::setNumThreads(pipelined ? -1 : 1); // -1: OpenCV's default
}

} // namespace te::web
