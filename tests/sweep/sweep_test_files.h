#pragma once
// A temporary folder for a sweep test, removed with the object (also when the test fails).
#include <string>

namespace nmg::sweep::test {

class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::string& path() const { return path_; }
  // Writes `text` to path()/name and returns its path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

std::string source_path(const std::string& relative);
std::string read_text(const std::string& path);

}  // namespace nmg::sweep::test
