#include "app/gui/digit_player.h"

#include <utility>

#include "render/digit_snapshot.h"

namespace stride::app::gui {
namespace {

using Clock = std::chrono::steady_clock;

/// Wall time between two frames the worker copies while it plays (the display rate).
constexpr std::chrono::milliseconds kPublishPeriod{16};
/// Behind the paced schedule by more than this (the simulation is slower than speed x real time), the pacing
/// starts a new schedule from now rather than catching up in a burst.
constexpr std::chrono::milliseconds kMaxLag{100};
/// The plot series take every 4th control tick (400 Hz / 4).
constexpr size_t kSampleEvery = 4;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

DigitPlayer::~DigitPlayer() { stop(); }

void DigitPlayer::start(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
                        const loop::CorridorRunOptions& options, bool paused) {
  stop();
  latest_ = {};
  outcome_.reset();
  abort_ = waiting_ = paused_ = false;
  reanchor_ = true;
  run_for_.reset();
  pause_at_.reset();
  if (paused) pause_at_ = 0.0;  // after the first physics step, on the schedule of t = 0
  last_publish_ = {};
  active_since_ = Clock::now();
  published_t_ = -1, previous_t_ = 0, active_wall_ = active_sim_ = active_sim_since_ = 0;
  next_sample_ = next_solve_ = published_replans_ = 0;
  edit_.reset();
  pending_pushes_.clear();
  result_.reset();
  pushes_.clear();
  options_ = options;
  corridor_ = std::make_shared<const Corridor>(corridor);
  error_t_.clear(), error_.clear(), solve_ms_.clear();
  title_ = scene.name.empty() ? "Digit" : scene.name + " (Digit)";
  worker_ = std::thread(&DigitPlayer::work, this, std::cref(model), scene, corridor, options);
}

void DigitPlayer::stop() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    abort_ = true;
  }
  wake_.notify_all();
  worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = {};
  outcome_.reset();
}

void DigitPlayer::work(const control::DigitModel& model, Scene scene, Corridor corridor,
                       loop::CorridorRunOptions options) {
  DigitOutcome o;
  try {
    const loop::CorridorRunResult r =
        loop::runCorridor(
            model, scene, corridor, options,
            [this](const control::DigitSimulation& sim, const ReplanningMpc& mpc) { observe(sim, mpc); },
            [this] { return takeEdit(); }, [this](double t) { return takePushes(t); });
    o.outcome = r.outcome, o.reason = r.reason, o.time = r.time, o.steps = r.steps;
    extendSeries(r.trace, r.metrics.mpc_ms);  // the last frame may be a display period old: the series to the end
    auto result = std::make_shared<const loop::CorridorRunResult>(r);
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
  } catch (const Aborted&) {
    return;
  } catch (const std::exception& e) {
    o.failed = true;
    o.reason = e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.error_t = error_t_, latest_.error = error_, latest_.solve_ms = solve_ms_;
  outcome_ = o;
}

void DigitPlayer::extendSeries(const control::DigitTrace& trace, const std::vector<double>& mpc_ms) {
  for (; next_sample_ < trace.t.size(); next_sample_ += kSampleEvery) {
    if (trace.phase[next_sample_] == static_cast<int>(control::GaitPhase::Stand)) continue;  // no LIP reference yet
    error_t_.push_back(static_cast<float>(trace.t[next_sample_]));
    error_.push_back(static_cast<float>((trace.com[next_sample_] - trace.com_reference[next_sample_]).norm()));
  }
  for (; next_solve_ < mpc_ms.size(); ++next_solve_) solve_ms_.push_back(static_cast<float>(mpc_ms[next_solve_]));
}

std::vector<loop::Push> DigitPlayer::takePushes(double t) {
  std::vector<loop::Push> taken;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    taken.swap(pending_pushes_);
  }
  for (loop::Push& p : taken) p.t = t, pushes_.push_back(p);
  return taken;
}

void DigitPlayer::push(const loop::Push& push) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_pushes_.push_back(push);
}

std::shared_ptr<const loop::CorridorRunResult> DigitPlayer::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_;
}

std::optional<Scene> DigitPlayer::takeEdit() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(edit_, std::nullopt);
}

void DigitPlayer::edit(const Scene& scene) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    edit_ = scene;
  }
  wake_.notify_all();
}

DigitFrame DigitPlayer::take(const control::DigitSimulation& sim, const ReplanningMpc& mpc) {
  extendSeries(sim.trace(), sim.metrics().mpc_ms);
  if (mpc.events().size() != published_replans_) corridor_ = std::make_shared<const Corridor>(mpc.corridor());
  published_replans_ = mpc.events().size();
  DigitFrame f;
  f.corridor = corridor_;
  f.replans = mpc.events();
  for (const loop::Push& p : options_.pushes)  // the scheduled ones that have begun, then the given ones
    if (p.t <= sim.time()) f.pushes.push_back(p);
  f.pushes.insert(f.pushes.end(), pushes_.begin(), pushes_.end());
  f.frame = render::digitSnapshot(sim, title_);
  f.frame.active_polytope = mpc.index();
  f.frame.predicted_path = mpc.prediction();
  f.t = sim.time();
  f.steps = sim.controller().steps();
  f.mpc_index = mpc.index();
  f.phase = control::toString(sim.controller().phase());
  f.tracking_error = (sim.lastTick().com - sim.lastTick().com_reference.position).norm();
  f.error_t = error_t_, f.error = error_, f.solve_ms = solve_ms_;
  const double wall = active_wall_ + seconds(Clock::now() - active_since_);
  const double simulated = active_sim_ + f.t - active_sim_since_;
  f.real_time_factor = wall > 0 ? simulated / wall : 0;
  return f;
}

void DigitPlayer::observe(const control::DigitSimulation& sim, const ReplanningMpc& mpc) {
  const double t = sim.time();
  // Where a pause holds the simulation on its schedule: the target it paused at (runFor() then counts from there,
  // so scripts see t = 3.000 s, not 3.0005 s), else the time it paused at.
  double pause_base = t;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (abort_) throw Aborted{};
    if (run_for_) pause_at_ = (waiting_ ? pause_base : previous_t_) + *run_for_, run_for_.reset();
    if (pause_at_ && t >= *pause_at_ - 1e-9) paused_ = true, pause_base = *pause_at_, pause_at_.reset();
    const Clock::time_point now = Clock::now();
    const bool replanned = mpc.events().size() != published_replans_;
    if ((t != published_t_ || replanned) && (paused_ || replanned || now - last_publish_ >= kPublishPeriod)) {
      lock.unlock();  // the UI reads the previous frame meanwhile
      DigitFrame f = take(sim, mpc);
      lock.lock();
      latest_ = std::move(f);
      published_t_ = t, last_publish_ = now;
      continue;  // the UI may have changed something meanwhile
    }
    if (!paused_) break;
    if (edit_ && waiting_) return;  // paused: runCorridor re-plans for the edit now and calls back (still paused)
    if (!waiting_) {  // entering the pause: the clock of the real-time factor stops
      active_wall_ += seconds(now - active_since_);
      active_sim_ += t - active_sim_since_;
      waiting_ = true;
    }
    wake_.wait(lock);
  }
  previous_t_ = t;
  Clock::time_point now = Clock::now();
  if (waiting_) {
    waiting_ = false;
    active_since_ = now, active_sim_since_ = t;
    reanchor_ = true;
  }
  if (max_) return;
  const Clock::time_point scheduled = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>((t - anchor_sim_) / speed_));
  if (reanchor_ || now - scheduled > kMaxLag) {
    anchor_wall_ = now, anchor_sim_ = t, reanchor_ = false;
    return;
  }
  wake_.wait_until(lock, scheduled, [&] { return abort_ || paused_ || reanchor_ || run_for_.has_value(); });
  if (abort_) throw Aborted{};
}

DigitFrame DigitPlayer::frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::optional<DigitOutcome> DigitPlayer::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

bool DigitPlayer::settled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_.has_value() || (paused_ && waiting_);
}

bool DigitPlayer::playing() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !paused_ && !outcome_;
}

void DigitPlayer::play() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
    pause_at_.reset();
  }
  wake_.notify_all();
}

void DigitPlayer::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = true;
}

void DigitPlayer::runFor(double dt) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    run_for_ = dt;
    paused_ = false;
  }
  wake_.notify_all();
}

void DigitPlayer::setSpeed(double speed, bool max) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    speed_ = speed, max_ = max;
    reanchor_ = true;
  }
  wake_.notify_all();
}

double DigitPlayer::speed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_;
}

bool DigitPlayer::maxSpeed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return max_;
}

}  // namespace stride::app::gui
