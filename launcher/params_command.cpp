#include "params_command.h"

#include <cstdio>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "nmg/models/parameter_docs.h"

namespace nmg::launcher {

namespace {

void print_section(const std::string& section) {
  std::printf("## `%s`\n\n%s\n", section.c_str(), models::parameter_markdown(section).c_str());
}

}  // namespace

int params_command(const ParamsOptions& opt) {
  if (!opt.update_docs.empty()) {
    const std::string text = read_input_file(opt.update_docs, "--update-docs");
    std::string updated;
    try {
      updated = models::with_parameter_tables(text);
    } catch (const std::invalid_argument& e) {
      throw InputError(opt.update_docs, "<!-- parameters: ... -->", e.what());
    }
    if (updated != text) std::ofstream(opt.update_docs) << updated;
    std::printf("%s: parameter tables %s\n", opt.update_docs.c_str(), updated == text ? "up to date" : "rewritten");
    return 0;
  }
  if (!opt.section.empty()) {
    try {
      print_section(opt.section);
    } catch (const std::invalid_argument& e) {
      throw InputError("(command line)", "section", e.what());
    }
    return 0;
  }
  for (const std::string& section : models::parameter_sections()) print_section(section);
  return 0;
}

}  // namespace nmg::launcher
