#include "params_command.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "nmg/core/input_error.h"
#include "nmg/models/parameter_docs.h"

namespace nmg::launcher {

namespace {

void print_section(const std::string& section) {
  std::printf("## `%s`\n\n%s\n", section.c_str(), models::parameter_markdown(section).c_str());
}

}  // namespace

int params_command(const ParamsOptions& opt) {
  if (!opt.update_docs.empty()) {
    std::ifstream in(opt.update_docs);
    if (!in) throw InputError(opt.update_docs, "(file)", "cannot be opened");
    std::stringstream text;
    text << in.rdbuf();
    std::string updated;
    try {
      updated = models::with_parameter_tables(text.str());
    } catch (const std::invalid_argument& e) {
      throw InputError(opt.update_docs, "<!-- parameters: ... -->", e.what());
    }
    if (updated != text.str()) std::ofstream(opt.update_docs) << updated;
    std::printf("%s: parameter tables %s\n", opt.update_docs.c_str(), updated == text.str() ? "up to date" : "rewritten");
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
