// Error raised for any OpenDSS input the reader cannot honour exactly: unsupported command,
// class or property, malformed value, missing file, dangling reference. It names where it was.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace nmg::network {

struct SourceLocation {
  std::filesystem::path file;
  int line = 0;  // 1-based; 0 when the problem is not tied to one line
};

class DssError : public std::runtime_error {
 public:
  DssError(SourceLocation where, std::string element, std::string property, std::string problem);

  const SourceLocation& where() const { return where_; }
  const std::string& element() const { return element_; }    // e.g. "line.l81", may be empty
  const std::string& property() const { return property_; }  // e.g. "length", may be empty
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string element_;
  std::string property_;
  std::string problem_;
};

}  // namespace nmg::network
