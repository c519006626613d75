#include "render/trace_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "planner/geometry/ellipse.h"
#include "render/render_pool.h"
#include "render/scene_model.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace stride::render {

using nlohmann::ordered_json;

namespace {

enum class Type { SeedPath, Seed, Iris, Polytope, Chebyshev, LineIntersect, Chain, Finished, Other };

struct Poly {
  std::vector<Vec2> vertices;
  std::vector<Vec2> normals;
  std::vector<double> offsets;
};

struct Event {
  Type type = Type::Other;
  std::string type_name, step;
  std::vector<Vec2> path;
  Vec2 point{0, 0}, from{0, 0}, to{0, 0};
  Poly polytope;
  Ellipse ellipse;
  std::optional<Ellipse> mvie;
  bool contains_seed = true, ok = true;
  int id = -1, index = -1, iteration = 0;
  std::optional<Vec2> waypoint, center;
  double radius = 0;
  std::string message;
};

Vec2 point(const ordered_json& j) { return Vec2(j.at(0).get<double>(), j.at(1).get<double>()); }

Ellipse ellipse(const ordered_json& j) {
  Ellipse e;
  const auto& C = j.at("C");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) e.C(r, c) = C.at(r).at(c).get<double>();
  e.d = point(j.at("d"));
  return e;
}

Poly polytope(const ordered_json& j) {
  Poly p;
  for (const auto& v : j.at("vertices")) p.vertices.push_back(point(v));
  for (const auto& n : j.at("P")) p.normals.push_back(point(n));
  for (const auto& b : j.at("b")) p.offsets.push_back(b.get<double>());
  if (p.normals.size() != p.offsets.size()) throw std::invalid_argument("P and b differ in length");
  return p;
}

Event parse(const ordered_json& j) {
  Event e;
  e.type_name = j.at("type").get<std::string>();
  e.step = j.value("step", std::string());
  const std::string& t = e.type_name;
  if (t == "seed_path") {
    e.type = Type::SeedPath;
    for (const auto& p : j.at("path")) e.path.push_back(point(p));
  } else if (t == "seed") {
    e.type = Type::Seed;
    e.point = point(j.at("point"));
  } else if (t == "iris_iteration") {
    e.type = Type::Iris;
    e.iteration = j.at("iteration").get<int>();
    e.ellipse = ellipse(j.at("ellipse"));
    e.polytope = polytope(j.at("polytope"));
    if (j.contains("mvie")) e.mvie = ellipse(j.at("mvie"));
    e.contains_seed = j.value("contains_seed", true);
  } else if (t == "polytope") {
    e.type = Type::Polytope;
    e.id = j.at("id").get<int>();
    e.point = point(j.at("seed"));
    e.polytope = polytope(j.at("polytope"));
    e.ellipse = ellipse(j.at("ellipse"));
  } else if (t == "chebyshev") {
    e.type = Type::Chebyshev;
    e.id = j.at("ids").at(0).get<int>();
    e.index = j.at("ids").at(1).get<int>();
    if (!j.at("center").is_null()) {
      e.center = point(j.at("center"));
      e.radius = j.value("radius", 0.0);
    }
  } else if (t == "line_intersect") {
    e.type = Type::LineIntersect;
    e.id = j.at("id").get<int>();
    e.from = point(j.at("from"));
    e.to = point(j.at("to"));
    e.point = point(j.at("point"));
  } else if (t == "chain") {
    e.type = Type::Chain;
    e.index = j.at("index").get<int>();
    e.id = j.at("id").get<int>();
    if (!j.at("waypoint").is_null()) e.waypoint = point(j.at("waypoint"));
  } else if (t == "finished") {
    e.type = Type::Finished;
    e.ok = j.value("ok", false);
    e.message = j.value("message", std::string());
  }
  return e;
}

std::vector<Vec2> ellipsePoints(const Ellipse& e, int n = 48) {
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    v.push_back(e.C * Vec2(std::cos(a), std::sin(a)) + e.d);
  }
  return v;
}

std::vector<Vec2> circlePoints(const Vec2& c, double r, int n = 40) {
  Ellipse e;
  e.C = r * Eigen::Matrix2d::Identity();
  e.d = c;
  return ellipsePoints(e, n);
}

/// The line {y : n . y = b} clipped to the box (Liang-Barsky); nullopt if it misses the box.
std::optional<std::pair<Vec2, Vec2>> clipLine(const Vec2& n, double b, const Box2& box) {
  const double len = n.norm();
  if (len < 1e-12) return std::nullopt;
  const Vec2 u = n / len;
  const Vec2 q = u * (b / len), dir(-u.y(), u.x());
  double t0 = -1e6, t1 = 1e6;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-12) {
      if (q[k] < box.min[k] || q[k] > box.max[k]) return std::nullopt;
      continue;
    }
    double a = (box.min[k] - q[k]) / dir[k], c = (box.max[k] - q[k]) / dir[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
  }
  if (t1 - t0 < 1e-6) return std::nullopt;
  return std::make_pair(Vec2(q + t0 * dir), Vec2(q + t1 * dir));
}

std::array<float, 4> rgba(float r, float g, float b, float a) { return {r, g, b, a}; }

OverlayPolyline line(std::vector<Vec2> pts, bool closed, std::array<float, 4> c, double width, double z,
                     const std::string& tag) {
  OverlayPolyline p;
  p.points = std::move(pts), p.closed = closed, p.rgba = c, p.width = width, p.z = z, p.tag = tag;
  return p;
}

OverlayDisc disc(const Vec2& c, double r, bool flat, std::array<float, 4> col, double z, const std::string& tag) {
  OverlayDisc d;
  d.center = c, d.radius = r, d.flat = flat, d.rgba = col, d.z = z, d.tag = tag;
  return d;
}

int holdFrames(double seconds, int fps) { return std::max(1, static_cast<int>(std::lround(seconds * fps))); }

}  // namespace

struct TraceAnimation::Impl {
  Scene scene;
  TraceAnimationOptions options;
  std::vector<Event> events;
  std::vector<int> first_frame;  ///< per event, plus the total at the end
};

TraceAnimation::TraceAnimation(const Scene& scene, const std::vector<ordered_json>& events,
                               const TraceAnimationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (options.fps < 1) throw std::invalid_argument("trace animation: fps must be positive");
  impl_->scene = scene;
  impl_->options = options;
  impl_->first_frame.push_back(0);
  for (size_t i = 0; i < events.size(); ++i) {
    Event e;
    try {
      e = parse(events[i]);
    } catch (const std::exception& ex) {
      throw std::invalid_argument("trace event " + std::to_string(i) + ": " + ex.what());
    }
    double hold = options.seed_hold;
    switch (e.type) {
      case Type::SeedPath: hold = options.seed_path_hold; break;
      case Type::Seed: hold = options.seed_hold; break;
      case Type::Iris: hold = options.iris_hold; break;
      case Type::Polytope: hold = options.polytope_hold; break;
      case Type::Chebyshev: hold = options.chebyshev_hold; break;
      case Type::LineIntersect: hold = options.line_intersect_hold; break;
      case Type::Chain: hold = options.chain_hold; break;
      case Type::Finished: hold = options.final_hold; break;
      case Type::Other: break;
    }
    // The last event is the final state, whatever it is.
    if (i + 1 == events.size()) hold = std::max(hold, options.final_hold);
    impl_->events.push_back(std::move(e));
    impl_->first_frame.push_back(impl_->first_frame.back() + holdFrames(hold, options.fps));
  }
}

TraceAnimation::~TraceAnimation() = default;
TraceAnimation::TraceAnimation(TraceAnimation&&) noexcept = default;

int TraceAnimation::frames() const { return impl_->first_frame.back(); }
int TraceAnimation::events() const { return static_cast<int>(impl_->events.size()); }

int TraceAnimation::eventAtFrame(int frame) const {
  const auto& ff = impl_->first_frame;
  if (impl_->events.empty()) return -1;
  frame = std::clamp(frame, 0, frames() - 1);
  return static_cast<int>(std::upper_bound(ff.begin(), ff.end(), frame) - ff.begin()) - 1;
}

int TraceAnimation::firstFrameOfEvent(int event) const {
  return impl_->first_frame.at(static_cast<size_t>(std::clamp(event, 0, events())));
}

FrameSnapshot TraceAnimation::snapshotAtEvent(int k) const {
  const auto& evs = impl_->events;
  const Scene& scene = impl_->scene;
  FrameSnapshot snap;
  snap.show_robot = false;
  snap.com = scene.start;
  if (evs.empty()) return snap;
  k = std::clamp(k, 0, static_cast<int>(evs.size()) - 1);

  // Replay events 0..k.
  std::vector<Vec2> seed_path;
  std::map<int, Poly> generated;          // id -> polytope
  std::vector<std::pair<int, int>> chain;  // (index, id)
  std::vector<Vec2> waypoints;
  bool has_seed = false;  // (not std::optional: GCC 12 warns spuriously about Eigen members in it)
  Vec2 seed{0, 0};
  const Event* current = nullptr;  // the IRIS iteration or returned polytope being shown
  bool finished = false, finished_ok = false;
  for (int i = 0; i <= k; ++i) {
    const Event& e = evs[i];
    switch (e.type) {
      case Type::SeedPath: seed_path = e.path; break;
      case Type::Seed: seed = e.point, has_seed = true, current = nullptr; break;
      case Type::Iris: current = &e; break;
      case Type::Polytope: generated[e.id] = e.polytope, current = &e; break;
      case Type::Chain:
        chain.emplace_back(e.index, e.id);
        if (e.waypoint) waypoints.push_back(*e.waypoint);
        break;
      case Type::Finished:
        finished = true, finished_ok = e.ok, current = nullptr, has_seed = false;
        break;
      default: break;
    }
  }
  if (finished && finished_ok) waypoints.push_back(scene.goal);
  const Event& now = evs[k];

  // The seed path.
  if (!seed_path.empty())
    snap.polylines.push_back(
        line(seed_path, false, rgba(0.15f, 0.15f, 0.15f, 0.7f), 0.018, 0.03, trace_tag::kSeedPath));
  // Generated polytopes not (yet) in the chain: grey outlines.
  for (const auto& [id, p] : generated) {
    const int pid = id;  // a structured binding cannot be captured in C++17
    const bool chained = std::any_of(chain.begin(), chain.end(), [&](const auto& c) { return c.second == pid; });
    if (!chained)
      snap.polylines.push_back(
          line(p.vertices, true, rgba(0.45f, 0.45f, 0.45f, 0.9f), 0.02, 0.035, trace_tag::kCandidate));
  }
  // The chain: closed outlines in the corridor's colours (each at its own height, as the model does).
  for (const auto& [index, id] : chain) {
    auto it = generated.find(id);
    if (it == generated.end()) continue;
    double r, g, b;
    polytopeColor(index, r, g, b);
    const bool newest = now.type == Type::Chain && now.index == index;
    snap.polylines.push_back(line(it->second.vertices, true, rgba(r * 0.8f, g * 0.8f, b * 0.8f, 1.0f),
                                  newest ? 0.05 : 0.032, 0.04 + 0.002 * (index % 8), trace_tag::kChain));
  }
  // The current IRIS polytope, its faces as lines across the workspace, its ellipse and MVIE.
  if (current) {
    const Poly& p = current->polytope;
    Box2 box = scene.workspace;
    for (size_t f = 0; f < p.normals.size(); ++f)
      if (auto seg = clipLine(p.normals[f], p.offsets[f], box))
        snap.polylines.push_back(line({seg->first, seg->second}, false, rgba(0.95f, 0.45f, 0.05f, 0.75f), 0.012,
                                      0.06, trace_tag::kHyperplane));
    snap.polylines.push_back(
        line(p.vertices, true, current->contains_seed ? rgba(0.85f, 0.1f, 0.55f, 1.0f) : rgba(0.9f, 0.1f, 0.1f, 1.0f),
             0.04, 0.08, trace_tag::kIris));
    snap.polylines.push_back(line(ellipsePoints(current->ellipse), true, rgba(0.1f, 0.35f, 0.95f, 1.0f), 0.03, 0.09,
                                  trace_tag::kEllipse));
    if (current->mvie)
      snap.polylines.push_back(line(ellipsePoints(*current->mvie), true, rgba(0.2f, 0.75f, 0.95f, 0.9f), 0.015, 0.095,
                                    trace_tag::kMvie));
  }
  // Transient: the Chebyshev ball of this event, the Poly_Line_Intersect of this event.
  if (now.type == Type::Chebyshev && now.center) {
    const bool good = now.radius > 0;
    const auto col = good ? rgba(0.1f, 0.7f, 0.25f, 1.0f) : rgba(0.9f, 0.15f, 0.1f, 1.0f);
    if (std::abs(now.radius) > 1e-3)
      snap.polylines.push_back(line(circlePoints(*now.center, std::abs(now.radius)), true, col, 0.025, 0.1,
                                    trace_tag::kChebyshev));
    snap.discs.push_back(disc(*now.center, 0.07, false, col, 0.12, trace_tag::kChebyshev));
  }
  if (now.type == Type::LineIntersect) {
    snap.polylines.push_back(line({now.from, now.to}, false, rgba(0.5f, 0.1f, 0.7f, 0.9f), 0.02, 0.1,
                                  trace_tag::kIntersect));
    snap.discs.push_back(disc(now.point, 0.1, false, rgba(0.5f, 0.1f, 0.7f, 1.0f), 0.12, trace_tag::kIntersect));
  }
  if (has_seed) snap.discs.push_back(disc(seed, 0.1, false, rgba(0.9f, 0.1f, 0.1f, 1.0f), 0.11, trace_tag::kSeed));
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const bool goal = finished_ok && i + 1 == waypoints.size();
    snap.discs.push_back(disc(waypoints[i], goal ? 0.16 : 0.1, false,
                              goal ? rgba(0.1f, 0.7f, 0.2f, 1.0f) : rgba(0.95f, 0.6f, 0.05f, 1.0f), 0.1,
                              trace_tag::kWaypoint));
  }

  // HUD: the step of Algorithm 1, the event, the corridor so far.
  std::string step = now.step.empty() ? now.type_name : now.step;
  if (now.type == Type::Iris && !now.contains_seed) step += " - seed left the polytope";
  if (now.type == Type::Chebyshev)
    step += now.center ? (now.radius > 0 ? " - overlap" : " - disjoint") : " - LP failed";
  if (now.type == Type::Finished) step += now.ok ? " - done" : " - failed: " + now.message;
  char ev[64], cor[96];
  std::snprintf(ev, sizeof ev, "%d / %zu  %s", k + 1, evs.size(), now.type_name.c_str());
  std::snprintf(cor, sizeof cor, "%zu polytopes, %zu waypoints", chain.size(), waypoints.size());
  snap.hud_left = {"Step", "Event", "Corridor"};
  snap.hud_right = {step, ev, cor};
  return snap;
}

int writeTraceVideo(const Scene& scene, const std::vector<ordered_json>& events, const std::string& path,
                    const TraceVideoOptions& options, ProgressSink* progress) {
  TraceAnimation anim(scene, events, options.animation);
  VideoOptions vopt;
  vopt.fps = options.animation.fps;
  VideoEncoder enc(path, options.width, options.height, vopt);
  const int n = anim.frames();
  int written = 0;
  RenderPoolOptions popt;
  popt.width = options.width, popt.height = options.height, popt.threads = options.threads;
  RenderPool pool(scene, popt, [&](const Image& frame) {
    enc.addFrame(frame);
    reportProgress(progress, "corridor video: frames", ++written, n);
  });
  for (int f = 0; f < n;) {  // each event's frame is rendered once and held for its frames
    const int e = anim.eventAtFrame(f);
    RenderJob job;
    job.snapshot = anim.snapshotAtEvent(e);
    for (job.repeat = 0; f < n && anim.eventAtFrame(f) == e; ++f) ++job.repeat;
    pool.submit(std::move(job));
  }
  pool.finish();
  enc.finish();
  return n;
}

}  // namespace stride::render
