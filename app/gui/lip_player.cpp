#include "app/gui/lip_player.h"

#include <algorithm>

#include "render/lip_snapshot.h"

namespace stride::gui {

LipPlayer::~LipPlayer() {
  if (future_.valid()) future_.wait();
}

void LipPlayer::start(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options) {
  clear();
  scene_ = scene;
  corridor_ = corridor;
  options_ = options;
  future_ = std::async(std::launch::async, [this] { return runSequentialMpc(scene_, corridor_, options_); });
}

void LipPlayer::clear() {
  if (future_.valid()) future_.wait();
  future_ = {};
  plan_.reset();
  error_.clear();
  playing_ = false;
  t_ = 0;
}

void LipPlayer::poll() {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    plan_ = std::make_unique<PlanResult>(future_.get());
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  future_ = {};
}

void LipPlayer::wait() {
  if (future_.valid()) future_.wait();
  poll();
}

double LipPlayer::duration() const { return plan_ ? planDuration(*plan_, options_.lip) : 0.0; }

void LipPlayer::advance(double dt) { t_ = std::clamp(t_ + dt, 0.0, duration()); }

void LipPlayer::step() { advance(options_.lip.T); }

void LipPlayer::tick(double dt) {
  if (!playing_) return;
  advance(dt * speed);
  if (t_ >= duration()) playing_ = false;
}

FrameSnapshot LipPlayer::snapshot() const { return lipSnapshot(scene_, corridor_, *plan_, options_, t_); }

}  // namespace stride::gui
