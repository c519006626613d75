#pragma once
// The CLI's progress line on stderr: "label  k/n  (rate/s, ETA 12 s)", redrawn in place at most every 0.2 s, and
// "label  k/n  done in 3.2 s" when finished; silent when quiet. Thread-safe. Counted work (the benches' items,
// done by worker threads) calls advance(); work that reports itself to a ProgressSink (planner/core/progress_sink.h:
// the seed-path search, the Digit run, the videos) gives the label, count and total with each report.
#include <chrono>
#include <mutex>
#include <string>

#include "planner/core/progress_sink.h"

namespace stride {

class Progress : public ProgressSink {
 public:
  /// Counted work: the label and the total known up front.
  Progress(std::string label, size_t total, bool quiet);
  /// Reported work: the label and the total come with the reports; nothing is drawn before the first.
  explicit Progress(bool quiet);
  ~Progress() override;
  void advance(size_t n = 1);
  /// The line shows floor(done) of ceil(total).
  void report(const char* label, double done, double total) override;
  void finish();

 private:
  void drawEvery200ms();
  void draw(bool final_line);
  std::string label_;
  size_t total_ = 0, done_ = 0;
  bool quiet_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace stride
