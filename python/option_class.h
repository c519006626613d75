#pragma once
// Binds a C++ option struct as a Python class whose fields read like the CLI's --help: each field's docstring
// states what it is, its default (read from the struct the CLI starts from, never restated) and the header that
// defines it; repr() lists every field with its value.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

namespace stride::py {

template <class T>
class OptionClass {
 public:
  /// `defaults`: the values the CLI starts from (T{} unless the command builds them otherwise, as Digit's run).
  OptionClass(pybind11::module_& m, const char* name, const std::string& doc, std::string source, T defaults = T{})
      : cls_(m, name, doc.c_str()),
        source_(std::move(source)),
        defaults_(std::move(defaults)),
        names_(std::make_shared<std::vector<std::string>>()) {
    const T d = defaults_;
    cls_.def(pybind11::init([d]() { return T(d); }), "The defaults (the CLI's).");
    cls_.def(
        "copy", [](const T& t) { return T(t); }, "An independent copy.");
    cls_.def("__copy__", [](const T& t) { return T(t); });
    cls_.def("__deepcopy__", [](const T& t, pybind11::dict) { return T(t); });
    auto names = names_;
    cls_.def("__repr__", [names, name](pybind11::object self) {
      std::string s = std::string(name) + "(";
      for (size_t i = 0; i < names->size(); ++i)
        s += (i ? ", " : "") + (*names)[i] + "=" + std::string(pybind11::repr(self.attr((*names)[i].c_str())));
      return s + ")";
    });
  }

  /// The field `member` as the attribute `name`; `help` says what it is (and its CLI option, if any).
  template <class V>
  OptionClass& field(const char* name, V T::*member, const std::string& help) {
    const std::string def = pybind11::repr(pybind11::cast(defaults_.*member));
    cls_.def_readwrite(name, member, (help + "\nDefault: " + def + " (" + source_ + ")").c_str());
    names_->push_back(name);
    return *this;
  }

  pybind11::class_<T>& cls() { return cls_; }

 private:
  pybind11::class_<T> cls_;
  std::string source_;
  T defaults_;
  std::shared_ptr<std::vector<std::string>> names_;
};

}  // namespace stride::py
