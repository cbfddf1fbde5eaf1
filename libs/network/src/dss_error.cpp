#include "nmg/network/dss_error.hpp"

namespace nmg::network {
namespace {
std::string describe(const SourceLocation& where, const std::string& element, const std::string& property,
                     const std::string& problem) {
  std::string text = where.file.string();
  if (where.line > 0) text += ":" + std::to_string(where.line);
  text += ": ";
  if (!element.empty()) text += element + ": ";
  if (!property.empty()) text += "property '" + property + "': ";
  return text + problem;
}
}  // namespace

DssError::DssError(SourceLocation where, std::string element, std::string property, std::string problem)
    : std::runtime_error(describe(where, element, property, problem)),
      where_(std::move(where)),
      element_(std::move(element)),
      property_(std::move(property)),
      problem_(std::move(problem)) {}

}  // namespace nmg::network
