#pragma once
// Long work called from Python (corridor building, MPC, Digit simulation, rendering) runs without the GIL, so that
// threads (concurrent.futures.ThreadPoolExecutor) run scenes in parallel, and reports to a WorkHook: the
// ProgressSink (planner/core/progress_sink.h) the libraries report to, the same calls that feed the CLI's progress
// line, and, where a library has no such call, the hook of the work (the corridor's observer, the MPC's per-step
// callback).
#include <pybind11/pybind11.h>

#include <chrono>
#include <utility>

#include "planner/core/progress_sink.h"

namespace stride::py {

class WorkHook : public ProgressSink {
 public:
  /// `progress`: None, or a callable progress(label, done, total) (total 0: unknown).
  explicit WorkHook(pybind11::object progress);
  /// Called by the work (without the GIL, on any thread) after each piece: at most every 0.1 s of wall clock
  /// (always when done reaches total), takes the GIL, runs Python's signal handlers (Ctrl-C raises
  /// KeyboardInterrupt in the main thread) and the progress callback. When either raised, throws
  /// pybind11::error_already_set: the work unwinds (its outputs are written atomically or not at all) and the
  /// exception is raised in Python.
  void report(const char* label, double done, double total) override;

 private:
  pybind11::object progress_;
  std::chrono::steady_clock::time_point last_;
};

/// f() with the GIL released (it must not touch Python objects except through WorkHook::report).
template <class F>
auto withoutGil(F&& f) {
  pybind11::gil_scoped_release release;
  return std::forward<F>(f)();
}

}  // namespace stride::py
