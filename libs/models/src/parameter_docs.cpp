#include "nmg/models/parameter_docs.h"

#include <stdexcept>

#include "nmg/models/model_parameters.h"
#include "nmg/scenario/scenario_parameters.h"

namespace nmg::models {

namespace {

const std::string kOpen = "<!-- parameters: ";
const std::string kOpenEnd = " -->";
const std::string kClose = "<!-- /parameters -->";

}  // namespace

std::vector<std::string> parameter_sections() {
  return {"time", "communication", "dds", "security", "hosts", "plant.standin", "plant.command_limits", "output",
          "plant.emt", "agents.paper", "relays.paper"};
}

std::vector<params::DocRow> section_doc_rows(const std::string& section) {
  std::vector<params::DocRow> rows = scenario_doc_rows(section);
  if (rows.empty()) rows = model_doc_rows(section);
  if (rows.empty()) throw std::invalid_argument("no parameters are declared for section '" + section + "'");
  return rows;
}

std::string parameter_markdown(const std::string& section) { return params::markdown_table(section_doc_rows(section)); }

std::string with_parameter_tables(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find(kOpen, at);
    if (open == std::string::npos) return out + text.substr(at);
    const std::size_t name_end = text.find(kOpenEnd, open);
    const std::size_t close = text.find(kClose, open);
    if (name_end == std::string::npos || close == std::string::npos || close < name_end) {
      throw std::invalid_argument("a '" + kOpen + "SECTION -->' marker without its '" + kClose + "'");
    }
    const std::string section = text.substr(open + kOpen.size(), name_end - open - kOpen.size());
    const std::size_t body = name_end + kOpenEnd.size();
    out += text.substr(at, body - at) + "\n" + parameter_markdown(section);
    at = close;
    out += text.substr(at, kClose.size());
    at += kClose.size();
  }
}

}  // namespace nmg::models
