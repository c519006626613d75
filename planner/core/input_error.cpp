#include "planner/core/input_error.h"

namespace stride {

static std::string compose(const std::string& file, const std::string& field, const std::string& problem) {
  std::string s = file;
  if (!field.empty()) s += (s.empty() ? "" : ": ") + field;
  return s + (s.empty() ? "" : ": ") + problem;
}

InputError::InputError(std::string file, std::string field, std::string problem)
    : std::runtime_error(compose(file, field, problem)),
      file_(std::move(file)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

}  // namespace stride
