#pragma once
// Errors in user input: each names the file, the field (a JSON path such as `static_obstacles[3].vertices[2]`)
// and the problem. The CLI maps InputError to exit code 2.
#include <stdexcept>
#include <string>

namespace stride {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, std::string problem);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, field_, problem_;
};

}  // namespace stride
