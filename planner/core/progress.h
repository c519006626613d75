#pragma once
// A progress line on stderr for long work: "label  k/n  (rate/s, ETA 12 s)", redrawn in place at most every
// 0.2 s; silent when quiet. Thread-safe: workers call advance().
#include <chrono>
#include <mutex>
#include <string>

namespace stride {

class Progress {
 public:
  Progress(std::string label, size_t total, bool quiet);
  ~Progress();
  void advance(size_t n = 1);
  void finish();

 private:
  void draw(bool final_line);
  std::string label_;
  size_t total_, done_ = 0;
  bool quiet_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace stride
