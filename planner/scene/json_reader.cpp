#include "planner/scene/json_reader.h"

#include <cmath>

namespace stride {
namespace {

std::string typeName(const nlohmann::json& v) { return v.type_name(); }

/// "line L, column C" of the 0-based byte offset `offset` in `text`.
std::string lineColumn(const std::string& text, size_t offset) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

/// Locates the failing token: nlohmann reports an overflowing number (1e999) as out_of_range, without a position.
struct ErrorLocator : nlohmann::json_sax<nlohmann::json> {
  size_t token_start = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception&) override {
    token_start = position >= last_token.size() ? position - last_token.size() : 0;
    return false;
  }
};

}  // namespace

nlohmann::json JsonField::parse(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string what = e.what();
    auto pos = what.find("syntax error");
    throw InputError(file, "", "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                                   ": " + (pos != std::string::npos ? what.substr(pos) : what));
  } catch (const nlohmann::json::out_of_range& e) {  // 406: a number literal overflows a double, e.g. 1e999
    ErrorLocator locator;
    nlohmann::json::sax_parse(text, &locator);
    std::string what = e.what();
    auto pos = what.find("number overflow");
    throw InputError(file, "", "number is not finite at " + lineColumn(text, locator.token_start) + ": " +
                                   (pos != std::string::npos ? what.substr(pos) : what));
  }
}

bool JsonField::has(const std::string& key) const { return v_->is_object() && v_->contains(key); }

void JsonField::fail(const std::string& problem) const { throw InputError(file_, path_, problem); }

void JsonField::requireFormat(const std::string& format) const {
  if (!v_->is_object()) fail(path_.empty() ? "expected a JSON object at the top level" : "expected a JSON object");
  if (!has("format") || !(*v_)["format"].is_string() || (*v_)["format"].get<std::string>() != format)
    throw InputError(file_, path_.empty() ? "format" : path_ + ".format",
                     "missing or wrong format tag (expected \"" + format + "\")");
}

JsonField JsonField::operator[](const std::string& key) const {
  if (!v_->is_object()) fail("expected an object, got " + typeName(*v_));
  auto it = v_->find(key);
  std::string p = path_.empty() ? key : path_ + "." + key;
  if (it == v_->end()) throw InputError(file_, p, "missing field");
  return JsonField(*it, file_, p);
}

JsonField JsonField::operator[](size_t index) const {
  return JsonField(v_->at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

size_t JsonField::arraySize() const {
  if (!v_->is_array()) fail("expected an array, got " + typeName(*v_));
  return v_->size();
}

double JsonField::number() const {
  if (!v_->is_number()) fail("expected a number, got " + typeName(*v_));
  double x = v_->get<double>();
  if (!std::isfinite(x)) fail("number is not finite");
  return x;
}

int JsonField::integer(int lo, int hi) const {
  const double x = number();
  if (x != std::floor(x) || x < lo || x > hi)
    fail("expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(x);
}

bool JsonField::boolean() const {
  if (!v_->is_boolean()) fail("expected true or false, got " + typeName(*v_));
  return v_->get<bool>();
}

std::string JsonField::string() const {
  if (!v_->is_string()) fail("expected a string, got " + typeName(*v_));
  return v_->get<std::string>();
}

Vec2 JsonField::point() const {
  if (arraySize() != 2) fail("expected [x, y] (2 numbers), got " + std::to_string(v_->size()) + " elements");
  return Vec2((*this)[0].number(), (*this)[1].number());
}

}  // namespace stride
