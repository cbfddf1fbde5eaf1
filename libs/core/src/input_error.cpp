#include "nmg/core/input_error.h"

namespace nmg {

InputError::InputError(std::string file, std::string field, std::string problem)
    : std::runtime_error(file + ": " + field + ": " + problem),
      file_(std::move(file)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

}  // namespace nmg
