// WebPage: what a ThirdEye program in the browser tells its page, and the
// page's animation loop. The page's JavaScript (web/thirdeye.js) defines the
// Module hooks these call: teOnReady(), teOnError(text), teOnStatus(text),
// teOnResult(text).
//
//   te::webRunMainLoop([&] { return app.step(); });   // returns at once
//   te::webReportError(e.what());                      // #error and console.error
#pragma once

#include <functional>
#include <string>

namespace te {

/// Calls `frame` once per animation frame (requestAnimationFrame) until it
/// returns false. Returns immediately; the page keeps the program alive.
void webRunMainLoop(std::function<bool()> frame);
/// The page's error element (id "error") and console.error.
void webReportError(const std::string& text);
/// A line of status text for the page (what runs, which variant).
void webReportStatus(const std::string& text);
/// The program is set up and draws: resolves window.thirdeye.ready.
void webReportReady();
/// A finished result (the bench's JSON) for the page: Module.teOnResult(text).
void webReportResult(const std::string& text);

} // namespace te
