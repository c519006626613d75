#pragma once
// The one hook long work reports through: after each piece, the work (the seed-path search, the Digit run, the
// videos) calls report(label, done, total) on the thread doing it, whoever passed the sink. The CLI's progress line
// on stderr (planner/core/progress.h) is one sink, the Python module's callback (python/work_hook.h) another. A
// sink may throw to stop the work (the Python one does on Ctrl-C): the work unwinds, leaving no half-written
// output, and the exception reaches the caller.
namespace stride {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// `done` of `total` units (total 0: unknown) of the work `label` names, e.g. "run (digit): simulated s".
  virtual void report(const char* label, double done, double total) = 0;
};

/// sink->report(label, done, total), when there is a sink.
inline void reportProgress(ProgressSink* sink, const char* label, double done, double total) {
  if (sink) sink->report(label, done, total);
}

}  // namespace stride
