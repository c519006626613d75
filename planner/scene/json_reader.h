#pragma once
// Reading JSON input with errors that name the file and the JSON path of the offending field, e.g.
// "maps/a.json: static_obstacles[3].vertices[2]: expected a number, got a string".
#include <nlohmann/json.hpp>
#include <string>

#include "planner/core/input_error.h"
#include "planner/geometry/vec2.h"

namespace stride {

/// A JSON value together with its path inside a file, for error messages.
class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string file, std::string path)
      : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

  /// Parses `text`; malformed JSON throws InputError with line and column.
  static nlohmann::json parse(const std::string& text, const std::string& file);

  const nlohmann::json& value() const { return *v_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  bool has(const std::string& key) const;

  JsonField operator[](const std::string& key) const;  ///< required member of an object
  JsonField operator[](size_t index) const;            ///< element of an array
  size_t arraySize() const;                            ///< the value must be an array

  double number() const;            ///< finite number
  int integer(int lo, int hi) const;  ///< whole number in [lo, hi]
  bool boolean() const;
  std::string string() const;
  Vec2 point() const;               ///< [x, y], finite
  [[noreturn]] void fail(const std::string& problem) const;
  /// The value must be an object whose "format" member is `format` (the tag of stride's file formats); errors
  /// name "format" under this field's path.
  void requireFormat(const std::string& format) const;

 private:
  const nlohmann::json* v_;
  std::string file_, path_;
};

}  // namespace stride
