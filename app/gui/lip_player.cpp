#include "app/gui/lip_player.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/lip_snapshot.h"

namespace stride::app::gui {

LipPlayer::~LipPlayer() {
  if (future_.valid()) future_.wait();
  if (replan_future_.valid()) replan_future_.wait();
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
  if (replan_future_.valid()) replan_future_.wait();
  future_ = {};
  replan_future_ = {};
  plan_.reset();
  replan_done_.reset();
  error_.clear();
  playing_ = false;
  t_ = 0;
  ++revision_;
}

void LipPlayer::poll() {
  if (replan_future_.valid() && replan_future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    finishReplan(replan_future_.get());
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    plan_ = std::make_unique<PlanResult>(future_.get());
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  future_ = {};
  ++revision_;
}

void LipPlayer::wait() {
  if (future_.valid()) future_.wait();
  if (replan_future_.valid()) replan_future_.wait();
  poll();
}

int LipPlayer::currentStep() const {
  const int n = static_cast<int>(plan_->steps.size());
  return std::clamp(static_cast<int>(std::floor(t_ / options_.lip.T)), 0, n - 1);  // as lipSnapshot
}

int LipPlayer::replan(const Scene& scene, const CorridorPipelineOptions& corridor_options) {
  const int k = currentStep();
  const PlanStep& st = plan_->steps[k];
  replan_future_ = std::async(std::launch::async, [scene, corridor_options, options = options_, k, x = st.x,
                                                   foot = st.side] {
    const auto t0 = std::chrono::steady_clock::now();
    Continuation c;
    c.scene = scene;
    c.k = k;
    c.event.t = k * options.lip.T;
    c.event.from = outputOf(x);
    c.event.cause = "scene changed";
    Scene from_here = scene;
    from_here.start = c.event.from;
    try {
      CorridorPipelineResult r = buildCorridorForScene(from_here, corridor_options);
      if (r.ok) {
        c.event.kind = ReplanKind::Rebuilt;
        c.event.polytopes = r.corridor.corridor.size();
        c.tail = runSequentialMpcFrom(scene, r.corridor.corridor, options, x, k, foot);
      } else {
        c.event.reason = r.reason;
      }
    } catch (const std::exception& e) {
      c.event.kind = ReplanKind::Failed;
      c.event.reason = e.what();
    }
    c.event.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return c;
  });
  return k;
}

void LipPlayer::finishReplan(Continuation c) {
  replan_done_ = c.event;
  if (c.event.kind == ReplanKind::Failed) return;
  PlanResult& p = *plan_;
  p.distance = c.tail.distance;
  for (int j = 0; j < c.k; ++j) p.distance += (outputOf(p.steps[j + 1].x) - outputOf(p.steps[j].x)).norm();  // kept
  p.steps.resize(c.k);
  p.steps.insert(p.steps.end(), c.tail.steps.begin(), c.tail.steps.end());
  p.status = c.tail.status;
  p.reason = c.tail.reason;
  p.final_state = c.tail.final_state;
  p.final_corridor = std::move(c.tail.final_corridor);
  p.replans.push_back(c.event);
  p.replans.insert(p.replans.end(), c.tail.replans.begin(), c.tail.replans.end());
  scene_ = std::move(c.scene);
  ++revision_;
}

std::optional<ReplanEvent> LipPlayer::takeReplan() {
  std::optional<ReplanEvent> e;
  std::swap(e, replan_done_);
  return e;
}

double LipPlayer::duration() const { return plan_ ? render::planDuration(*plan_, options_.lip) : 0.0; }

void LipPlayer::advance(double dt) {
  if (replanning()) return;
  t_ = std::clamp(t_ + dt, 0.0, duration());
}

void LipPlayer::step() { advance(options_.lip.T); }

void LipPlayer::tick(double dt) {
  if (!playing_) return;
  advance(dt * speed);
  if (t_ >= duration()) playing_ = false;
}

render::FrameSnapshot LipPlayer::snapshot() const {
  return render::lipSnapshot(scene_, corridor(), *plan_, options_, t_);
}

}  // namespace stride::app::gui
