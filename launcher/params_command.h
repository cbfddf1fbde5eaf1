#pragma once
// `nmg params`: the declared scenario parameters (key, unit, default, range,
// meaning) as the Markdown tables of docs/scenario.md, or those tables
// rewritten in place (--update-docs).
#include <string>

namespace nmg::launcher {

struct ParamsOptions {
  std::string section;      // empty: every section
  std::string update_docs;  // a Markdown file whose marked tables are rewritten
};

int params_command(const ParamsOptions& opt);

}  // namespace nmg::launcher
