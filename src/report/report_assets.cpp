// The bundled front end, embedded byte for byte by the assembler's .incbin (CMake passes the
// files' paths: COOPDYN_REPORT_SCRIPT_FILE, COOPDYN_REPORT_STYLE_FILE). Each blob is followed by
// its end label; the symbols are hidden, so a shared library exports none of them.
#include "report_assets.hpp"

#define COOPDYN_EMBED(symbol, file)                  \
  asm(".section .rodata\n"                           \
      ".hidden " #symbol "_begin\n"                  \
      ".hidden " #symbol "_end\n"                    \
      ".balign 16\n" #symbol "_begin:\n"             \
      ".incbin \"" file "\"\n" #symbol "_end:\n"     \
      ".previous\n")

COOPDYN_EMBED(coopdyn_report_script, COOPDYN_REPORT_SCRIPT_FILE);
COOPDYN_EMBED(coopdyn_report_style, COOPDYN_REPORT_STYLE_FILE);

extern "C" const char coopdyn_report_script_begin[], coopdyn_report_script_end[];
extern "C" const char coopdyn_report_style_begin[], coopdyn_report_style_end[];

namespace coopdyn::report::detail {

std::string_view reportScript() {
  return {coopdyn_report_script_begin, static_cast<std::size_t>(coopdyn_report_script_end - coopdyn_report_script_begin)};
}

std::string_view reportStyle() {
  return {coopdyn_report_style_begin, static_cast<std::size_t>(coopdyn_report_style_end - coopdyn_report_style_begin)};
}

}  // namespace coopdyn::report::detail
