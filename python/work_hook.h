#pragma once
// Long work called from Python (corridor building, MPC, Digit simulation, rendering) runs without the GIL, so that
// threads (concurrent.futures.ThreadPoolExecutor) run scenes in parallel, and reports through the hook each piece of
// work already has (the corridor's observer, the MPC's per-step callback, the Digit run's observer, the video's
// frame callback), which calls WorkHook::tick.
#include <pybind11/pybind11.h>

#include <chrono>
#include <string>
#include <utility>

namespace stride::py {

class WorkHook {
 public:
  /// `progress`: None, or a callable progress(label, done, total) (total 0: unknown); `label` names the work in
  /// the words of the CLI's progress line ("run (digit): simulated s").
  WorkHook(pybind11::object progress, std::string label);
  /// Called by the work (without the GIL) after each piece: at most every 0.1 s of wall clock (always with
  /// `force`), takes the GIL, runs Python's signal handlers (Ctrl-C raises KeyboardInterrupt in the main thread)
  /// and the progress callback. When either raised, throws pybind11::error_already_set: the work unwinds (its
  /// outputs are written atomically or not at all) and the exception is raised in Python.
  void tick(double done, double total, bool force = false);

 private:
  pybind11::object progress_;
  std::string label_;
  std::chrono::steady_clock::time_point last_;
};

/// f() with the GIL released (it must not touch Python objects except through WorkHook::tick).
template <class F>
auto withoutGil(F&& f) {
  pybind11::gil_scoped_release release;
  return std::forward<F>(f)();
}

}  // namespace stride::py
