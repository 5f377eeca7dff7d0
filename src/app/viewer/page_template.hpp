#pragma once
// The viewer page shell: viewer/template.html with the bundled viewer script
// (viewer/src/*.js + three.js + OrbitControls) inlined. Generated at build time by
// viewer/build.mjs into the build tree (cmake/viewer.cmake); holds the placeholder
// kDataPlaceholder exactly once, where the page's JSON data goes.
#include <string>

namespace regrip::app::viewer {

inline constexpr const char* kDataPlaceholder = "/*REGRIP_VIEW_DATA*/";

/// The page shell (UTF-8 HTML, about 600 KiB). Thread-safe.
const std::string& pageTemplate();

}  // namespace regrip::app::viewer
