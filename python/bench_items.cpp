// stride.read_bench_items: the per-item results any CLI bench stored with `--items DIR` (bench/items.h), read
// from the folders of its shards as `stride bench merge` reads them; the key and each item as dicts, and a field of
// every item as a NumPy array.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "bench/items.h"
#include "planner/core/input_error.h"
#include "python/bindings.h"
#include "python/corridor_build.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

bench::BenchItemSet readItems(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError("", "dirs", "no folder given");
  std::vector<std::string> names;
  for (const auto& d : dirs) names.push_back(d.string());
  return bench::readBenchItems(names);
}

/// The numeric (or boolean) field `name` of every item: NaN where the item is missing or the field null or absent;
/// InputError when no done item has it or it is not a number in one.
pyb::array_t<double> column(const bench::BenchItemSet& set, const std::string& name) {
  std::vector<double> v(set.results.size(), std::numeric_limits<double>::quiet_NaN());
  bool found = false;
  for (size_t i = 0; i < set.results.size(); ++i) {
    if (!set.results[i] || !set.results[i]->is_object()) continue;
    const auto f = set.results[i]->find(name);
    if (f == set.results[i]->end() || f->is_null()) continue;
    if (!f->is_number() && !f->is_boolean())
      throw InputError("", name, "not a number in item " + std::to_string(i) + " (" + f->dump() + ")");
    v[i] = f->is_boolean() ? double(f->get<bool>()) : f->get<double>();
    found = true;
  }
  if (!found) throw InputError("", name, "no item of bench " + set.key["bench"].dump() + " has this field");
  return pyb::array_t<double>(static_cast<pyb::ssize_t>(v.size()), v.data());
}

}  // namespace

void bindBenchItems(pyb::module_& m) {
  pyb::class_<bench::BenchItemSet>(m, "BenchItems",
                                   "The per-item results of one bench (stride.read_bench_items): one entry per item "
                                   "of the bench, None where no folder holds it yet.")
      .def_property_readonly(
          "bench", [](const bench::BenchItemSet& s) { return s.key["bench"].get<std::string>(); },
          "push | digit | mpc | corridor | render")
      .def_property_readonly(
          "key", [](const bench::BenchItemSet& s) { return pythonJson(s.key); },
          "the options the results depend on, as stored in every item (a dict with 'bench' and 'items')")
      .def_property_readonly(
          "results",
          [](const bench::BenchItemSet& s) {
            pyb::list l;
            for (const auto& r : s.results) l.append(r ? pythonJson(*r) : pyb::none());
            return l;
          },
          "each item's result as the bench stored it (a dict), None where missing")
      .def_property_readonly(
          "folders", [](const bench::BenchItemSet& s) { return s.folders; }, "the folders read")
      .def_property_readonly(
          "done", [](const bench::BenchItemSet& s) { return s.done(); }, "how many items are done")
      .def_property_readonly(
          "missing", [](const bench::BenchItemSet& s) { return s.missing(); }, "the indices of the items not done")
      .def("column", &column, pyb::arg("field"),
           "(items,) float64 array of the numeric or boolean field of every item (1.0 for true), NaN where the item "
           "is missing or the field null; stride.InputError when no item has it or it is not a number")
      .def("__len__", [](const bench::BenchItemSet& s) { return s.results.size(); })
      .def("__repr__", [](const bench::BenchItemSet& s) {
        return "BenchItems('" + s.key["bench"].get<std::string>() + "', " + std::to_string(s.done()) + " of " +
               std::to_string(s.results.size()) + " done)";
      });
  m.def("read_bench_items", &readItems, pyb::arg("dirs"),
        "The items a CLI bench stored with --items DIR (`stride bench corridor|mpc|push|digit|render`), read from "
        "the folders `dirs` (a list: the shards of one run) as `stride bench merge` reads them. Bad folders raise "
        "stride.InputError with the CLI's message (not a folder, no item, items of other options, two results for "
        "one item).");
  m.def(
      "read_bench_items", [](const std::filesystem::path& dir) { return readItems({dir}); }, pyb::arg("dir"),
      "The items of one folder.");
}

}  // namespace stride::py
