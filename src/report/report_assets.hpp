// Inside the report layer: the page's script and style sheet, built from report/ by esbuild
// (three.js, uPlot and coopdyn's own front end, bundled and minified) and embedded in the library
// at build time (report_assets.cpp), so that a report needs no file beside the executable.
#pragma once

#include <string_view>

namespace coopdyn::report::detail {

std::string_view reportScript();
std::string_view reportStyle();

}  // namespace coopdyn::report::detail
