#pragma once
// docs/scenario.md's parameter tables are generated from the declarations
// (scenario_parameters.h, model_parameters.h): each sits between
//   <!-- parameters: SECTION -->  and  <!-- /parameters -->
// `nmg params --update-docs docs/scenario.md` rewrites them, and a test fails
// when the file and the declarations disagree.
#include <string>
#include <vector>

#include "nmg/scenario/parameter_table.h"

namespace nmg::models {

// Every section with declared parameters, in the docs' order.
std::vector<std::string> parameter_sections();

// The docs' rows of one section, wherever it is declared; std::invalid_argument
// for a section without declarations.
std::vector<params::DocRow> section_doc_rows(const std::string& section);

// The Markdown table of one section; std::invalid_argument for an unknown one.
std::string parameter_markdown(const std::string& section);

// The text with every marked table replaced by the declarations' table;
// std::invalid_argument for an unknown section or an unclosed marker.
std::string with_parameter_tables(const std::string& text);

}  // namespace nmg::models
