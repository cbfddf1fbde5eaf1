#pragma once
// Bad input: names the file, the field (or line) and the problem. The
// launcher turns it into exit code 2.
#include <stdexcept>
#include <string>

namespace nmg {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, std::string problem);

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, field_, problem_;
};

}  // namespace nmg
