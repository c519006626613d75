#include "python/work_hook.h"

namespace stride::py {

namespace pyb = pybind11;

WorkHook::WorkHook(pyb::object progress) : progress_(std::move(progress)), last_(std::chrono::steady_clock::now()) {}

void WorkHook::report(const char* label, double done, double total) {
  const auto now = std::chrono::steady_clock::now();
  if (!(total > 0 && done >= total) && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  pyb::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
  if (!progress_.is_none()) progress_(label, done, total);  // a Python exception comes as error_already_set
}

}  // namespace stride::py
