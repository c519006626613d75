#include "planner/core/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride {

Progress::Progress(std::string label, size_t total, bool quiet) : Progress(quiet) {
  label_ = std::move(label);
  total_ = total;
}

Progress::Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {
  last_draw_ = start_ - std::chrono::seconds(1);
}

Progress::~Progress() { finish(); }

void Progress::advance(size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  drawEvery200ms();
}

void Progress::report(const char* label, double done, double total) {
  std::lock_guard<std::mutex> lock(mutex_);
  label_ = label;
  done_ = static_cast<size_t>(std::floor(std::max(0.0, done)));
  total_ = static_cast<size_t>(std::ceil(std::max(0.0, total)));
  drawEvery200ms();
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

void Progress::drawEvery200ms() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ <= std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  draw(false);
}

void Progress::draw(bool final_line) {
  if (quiet_ || label_.empty()) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  double eta = rate > 0 && total_ > done_ ? (total_ - done_) / rate : 0.0;
  if (final_line)
    std::fprintf(stderr, "\r%s  %zu/%zu  done in %.1f s          \n", label_.c_str(), done_, total_, elapsed);
  else
    std::fprintf(stderr, "\r%s  %zu/%zu  (%.1f/s, ETA %.0f s)   ", label_.c_str(), done_, total_, rate, eta);
  std::fflush(stderr);
}

}  // namespace stride
