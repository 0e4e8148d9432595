#include <emscripten/em_js.h>
#include <emscripten/emscripten.h>
#include <memory>
#include <thirdeye/platform/WebPage.hpp>
#include <utility>

// The page's hooks (web/thirdeye.js); called from the browser thread only.
EM_JS(void, te_page_error, (const char* text), {
    var t = UTF8ToString(text);
    if (Module['teOnError'])
        Module['teOnError'](t);
    else
        console.error(t);
});
EM_JS(void, te_page_status, (const char* text), {
    if (Module['teOnStatus'])
        Module['teOnStatus'](UTF8ToString(text));
});
EM_JS(void, te_page_result, (const char* text), {
    if (Module['teOnResult'])
        Module['teOnResult'](UTF8ToString(text));
});
EM_JS(void, te_page_ready, (), {
    if (Module['teOnReady'])
        Module['teOnReady']();
});

namespace te {

namespace {

void frameCallback(void* arg) {
    auto* frame = static_cast<std::function<bool()>*>(arg);
    if (!(*frame)()) {
        emscripten_cancel_main_loop();
        delete frame; // set_main_loop_arg does not own it
    }
}

} // namespace

void webRunMainLoop(std::function<bool()> frame) {
    auto* owned = new std::function<bool()>(std::move(frame));
    // fps 0: requestAnimationFrame; no simulated infinite loop, so the
    // caller returns (main() ends; the runtime stays for the callbacks).
    emscripten_set_main_loop_arg(&frameCallback, owned, 0, 0);
}

void webReportError(const std::string& text) {
    te_page_error(text.c_str());
}

void webReportStatus(const std::string& text) {
    te_page_status(text.c_str());
}

void webReportResult(const std::string& text) {
    te_page_result(text.c_str());
}

void webReportReady() {
    te_page_ready();
}

} // namespace te
