// The option structs of the CLI (the ones its commands fill from their flags), bound with their own defaults:
// help(stride.CorridorPipelineOptions) lists what `stride corridor --help` sets, one level down.
#include "loop/corridor_run.h"
#include "loop/push_schedule.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/map_generator.h"
#include "python/bindings.h"
#include "python/option_class.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

void bindEnums(pyb::module_& m) {
  pyb::enum_<SeedPathMethod>(m, "SeedPathMethod", "The seed path's search (the CLI's --seed-path).")
      .value("rrtstar", SeedPathMethod::RrtStar)
      .value("thetastar", SeedPathMethod::ThetaStar);
  pyb::enum_<CorridorMethod>(m, "CorridorMethod", "The corridor's construction (the CLI's --method).")
      .value("iris", CorridorMethod::Iris)
      .value("liu", CorridorMethod::Liu);
  pyb::enum_<MovingBarriers>(m, "MovingBarriers", "How moving obstacles enter MPC(i) (--discrete-moving-barriers).")
      .value("swept", MovingBarriers::Swept)
      .value("discrete", MovingBarriers::Discrete);
  pyb::enum_<SolverKind>(m, "SolverKind", "The MPC solver (the CLI's --solver).")
      .value("fast", SolverKind::Fast)
      .value("ipopt", SolverKind::Ipopt);
  pyb::enum_<Foot>(m, "Foot", "A foot.").value("left", Foot::Left).value("right", Foot::Right);
}

void bindCorridorOptions(pyb::module_& m) {
  OptionClass<GridSearchOptions>(m, "GridSearchOptions", "Theta*'s grids.", "planner/corridor/grid_seed_path.h")
      .field("grid_cell", &GridSearchOptions::grid_cell, "m, the first grid's cell")
      .field("min_grid_cell", &GridSearchOptions::min_grid_cell, "m, the finest cell tried before 'no path'")
      .field("max_grid_cells", &GridSearchOptions::max_grid_cells, "bound on one grid's cells")
      .field("heuristic_weight", &GridSearchOptions::heuristic_weight, "w of f = g + w h (1: the shortest grid path)");
  OptionClass<ClearanceSeedOptions>(m, "ClearanceSeedOptions", "Theta*'s seed points at the clearance maxima.",
                                    "planner/corridor/seed_clearance.h")
      .field("enabled", &ClearanceSeedOptions::enabled, "add the clearance maxima to the Theta* seed path")
      .field("spacing", &ClearanceSeedOptions::spacing, "m between clearance samples along a segment")
      .field("prominence", &ClearanceSeedOptions::prominence, "m a maximum stands above its sides");
  OptionClass<SeedPathOptions>(m, "SeedPathOptions", "The seed path of Algorithm 1 (RRT* or Theta*).",
                               "planner/corridor/seed_path.h")
      .field("method", &SeedPathOptions::method, "search (--seed-path)")
      .field("grid", &SeedPathOptions::grid, "Theta*'s grids")
      .field("clearance_seeds", &SeedPathOptions::clearance_seeds, "Theta*'s seed points at the clearance maxima")
      .field("iterations", &SeedPathOptions::iterations, "RRT* iterations (--rrt-iterations)")
      .field("max_iterations", &SeedPathOptions::max_iterations, "RRT* iterations in all before 'no path'")
      .field("time_limit", &SeedPathOptions::time_limit, "s of wall clock for RRT*, 0: none")
      .field("range", &SeedPathOptions::range, "m, RRT* extension range, 0: OMPL's choice")
      .field("goal_bias", &SeedPathOptions::goal_bias, "probability of sampling the goal")
      .field("clearance", &SeedPathOptions::clearance, "m kept beyond the robot radius")
      .field("seed", &SeedPathOptions::seed, "RRT*'s random seed (--seed)");
  OptionClass<MvieOptions>(m, "MvieOptions", "The MVIE (maximum-volume inscribed ellipse) solver of IRIS.",
                           "planner/geometry/mvie.h")
      .field("gap_tolerance", &MvieOptions::gap_tolerance, "duality gap of -log det C at termination")
      .field("t_growth", &MvieOptions::t_growth, "barrier parameter growth per centering step")
      .field("max_newton_iterations", &MvieOptions::max_newton_iterations, "Newton iterations at most")
      .field("initial_t", &MvieOptions::initial_t, "t of the first centering step")
      .field("centering", &MvieOptions::centering, "half the squared Newton decrement ending a centering step")
      .field("final_centering", &MvieOptions::final_centering, "the same for the last centering step");
  OptionClass<IrisOptions>(m, "IrisOptions", "IRIS (Deits & Tedrake 2015), Generate_Polytopes of Algorithm 1.",
                           "planner/corridor/iris.h")
      .field("termination_threshold", &IrisOptions::termination_threshold,
             "relative growth of the ellipse's area "
             "below which IRIS stops")
      .field("max_iterations", &IrisOptions::max_iterations, "IRIS alternations at most")
      .field("initial_radius", &IrisOptions::initial_radius, "m, the first ellipse (a disc at the seed)")
      .field("face_margin", &IrisOptions::face_margin, "m, faces kept this far from the obstacles")
      .field("seed_margin", &IrisOptions::seed_margin, "m, the seed must stay this deep inside")
      .field("mvie", &IrisOptions::mvie, "the MVIE solver");
  OptionClass<CorridorOptions>(m, "CorridorOptions", "Algorithm 1 (PolyFsGen) on the seed path.",
                               "planner/corridor/poly_fs_gen.h")
      .field("iris", &CorridorOptions::iris, "IRIS")
      .field("min_overlap_radius", &CorridorOptions::min_overlap_radius,
             "m, Chebyshev radius two polytopes must share to count as intersecting (--min-overlap)")
      .field("widen_thin_overlaps", &CorridorOptions::widen_thin_overlaps,
             "one more IRIS region across a thin overlap (beyond the paper)")
      .field("max_polytopes", &CorridorOptions::max_polytopes, "bound on the corridor's length")
      .field("max_bridge_polytopes", &CorridorOptions::max_bridge_polytopes, "bound on one bridge's polytopes")
      .field("index_min_obstacles", &CorridorOptions::index_min_obstacles,
             "IRIS uses an R-tree from this many obstacles on");
  OptionClass<LiuOptions>(m, "LiuOptions", "Liu et al. 2017's corridor (the comparison of Fig. 4).",
                          "planner/corridor/liu_corridor.h")
      .field("cloud_resolution", &LiuOptions::cloud_resolution, "m between the obstacles' cloud points")
      .field("cloud_interior", &LiuOptions::cloud_interior, "cloud points inside obstacles too")
      .field("local_bbox", &LiuOptions::local_bbox, "m, the box around each segment")
      .field("clip_to_workspace", &LiuOptions::clip_to_workspace, "clip polytopes to the workspace")
      .field("plane_shift", &LiuOptions::plane_shift, "m, planes moved toward the segment")
      .field("min_overlap_radius", &LiuOptions::min_overlap_radius, "m, the overlaps' minimum Chebyshev radius");
  OptionClass<InflateOptions>(m, "InflateOptions", "The obstacles' inflation by the robot radius.",
                              "planner/geometry/inflate.h")
      .field("max_arc_step", &InflateOptions::max_arc_step, "rad per segment of a rounded corner")
      .field("rounding_margin", &InflateOptions::rounding_margin, "m, outward margin of the rounded corners");
  OptionClass<CorridorPipelineOptions>(
      m, "CorridorPipelineOptions",
      "Seed path + corridor: what `stride corridor` builds (its --seed, --seed-path, --method, --rrt-iterations, "
      "--min-overlap set seed_path.seed, seed_path.method, method, seed_path.iterations, corridor.min_overlap_radius; "
      "`stride run --safety-margin` sets safety_margin).",
      "planner/corridor/pipeline.h")
      .field("seed_path", &CorridorPipelineOptions::seed_path, "the seed path")
      .field("method", &CorridorPipelineOptions::method, "corridor method (--method)")
      .field("corridor", &CorridorPipelineOptions::corridor, "Algorithm 1's options (method iris)")
      .field("liu", &CorridorPipelineOptions::liu, "Liu et al.'s options (method liu)")
      .field("inflate", &CorridorPipelineOptions::inflate, "the obstacles' inflation")
      .field("safety_margin", &CorridorPipelineOptions::safety_margin,
             "m added to the robot radius for the corridor and the moving barriers (--safety-margin)");
}

void bindMpcOptions(pyb::module_& m) {
  OptionClass<LipParams>(m, "LipParams", "The 3-D LIP (paper Sec. II), Digit-like.", "planner/lip/lip_params.h")
      .field("H", &LipParams::H, "m, COM height")
      .field("T", &LipParams::T, "s, step duration")
      .field("g", &LipParams::g, "m/s^2, gravity");
  using P = MpcParams;
  OptionClass<P>(m, "MpcParams", "MPC(i) (paper (5), (9)-(14)); `stride plan --horizon` sets N.",
                 "planner/mpc/mpc_params.h")
      .field("N", &P::N, "horizon, steps (--horizon)")
      .field("reach_x_min", &P::reach_x_min, "m, reachability (5), heading frame")
      .field("reach_x_max", &P::reach_x_max, "m, reachability (5)")
      .field("reach_y_inner", &P::reach_y_inner, "m, |y| of reachability (5), inner")
      .field("reach_y_outer", &P::reach_y_outer, "m, |y| of reachability (5), outer")
      .field("delta_min", &P::delta_min, "m, COM travel per step (5), least")
      .field("delta_max", &P::delta_max, "m, COM travel per step (5), most")
      .field("utheta_max", &P::utheta_max, "rad, heading change per step")
      .field("W1", &P::W1, "terminal weights (13) on [x, y, theta, xd, yd]")
      .field("W2", &P::W2, "stage weights (14) on [x, y, theta, xd, yd]")
      .field("W3", &P::W3, "input weights (14)")
      .field("desired_speed", &P::desired_speed, "m/s of x_des toward the waypoint (0: at rest, the paper)")
      .field("desired_speed_taper", &P::desired_speed_taper, "s, taper of desired_speed near the waypoint")
      .field("input_weights_in_heading_frame", &P::input_weights_in_heading_frame, "W3 in the heading frame")
      .field("gamma", &P::gamma, "CBF rate (9), static faces")
      .field("gamma_nu", &P::gamma_nu, "CBF rate (10), moving obstacles")
      .field("moving_inclusion_distance", &P::moving_inclusion_distance, "m, moving obstacles within this enter")
      .field("moving_barriers", &P::moving_barriers, "swept, or discrete (--discrete-moving-barriers, the paper's)")
      .field("capture_lookahead", &P::capture_lookahead, "s (--capture-lookahead)")
      .field("swept_lookahead", &P::swept_lookahead, "s (--swept-lookahead)")
      .field("moving_lead", &P::moving_lead, "s (--moving-lead)")
      .field("recovery_gamma", &P::recovery_gamma, "Remark 3: gamma of the first retry")
      .field("recovery_delta_max", &P::recovery_delta_max, "Remark 3: m, travel bound of the last retry")
      .field("path_safety", &P::path_safety, "whole step paths in H_i (--no-path-safety: off)")
      .field("dcm_safety", &P::dcm_safety, "the DCM in H_i (--no-dcm-safety: off)")
      .field("dcm_gamma", &P::dcm_gamma, "rate of the DCM rows")
      .field("dcm_return_gamma", &P::dcm_return_gamma, "rate of the DCM rows while the DCM is outside H_i")
      .field("dcm_min_overlap", &P::dcm_min_overlap, "m, DCM rows only across overlaps this wide")
      .field("dcm_margin", &P::dcm_margin, "m, H_i shrunk by this for the DCM rows");
  OptionClass<SolveOptions>(m, "SolveOptions", "One MPC solve.", "planner/mpc/mpc_solver.h")
      .field("max_iterations", &SolveOptions::max_iterations, "SQP iterations")
      .field("ipopt_max_iterations", &SolveOptions::ipopt_max_iterations, "Ipopt iterations")
      .field("max_time_ms", &SolveOptions::max_time_ms, "ms per solve, 0: none (--solve-budget-ms)")
      .field("tolerance", &SolveOptions::tolerance, "optimality tolerance")
      .field("feasibility_tolerance", &SolveOptions::feasibility_tolerance, "feasibility tolerance");
  OptionClass<ReplanOptions>(m, "ReplanOptions", "Online re-planning (beyond the paper).",
                             "planner/mpc/replan_options.h")
      .field("enabled", &ReplanOptions::enabled, "re-plan when the output leaves H_i (--replan)")
      .field("on_parked", &ReplanOptions::on_parked,
             "re-plan when a moving obstacle parks on the corridor ahead (--no-parked-replan: off)")
      .field("outside_tolerance", &ReplanOptions::outside_tolerance, "m outside H_i before a re-plan")
      .field("max_replans", &ReplanOptions::max_replans, "re-plans at most");
  using PT = PathTimingOptions;
  OptionClass<PT>(m, "PathTimingOptions",
                  "When to be where along the corridor against the moving obstacles (beyond the paper): the schedule "
                  "that holds back the MPC's cost waypoint before a passage the obstacles will sweep.",
                  "planner/mpc/path_timing.h")
      .field("enabled", &PT::enabled, "the schedule (--no-path-timing: off)")
      .field("speed", &PT::speed, "m/s along the path, 0: speed_fraction x the cruise speed")
      .field("speed_fraction", &PT::speed_fraction, "of the cruise speed, when speed is 0")
      .field("dt", &PT::dt, "s per time layer of the search")
      .field("clearance", &PT::clearance, "m beyond the robot radius that the schedule keeps off the obstacles")
      .field("window", &PT::window, "m of path ahead planned at once")
      .field("retreat", &PT::retreat, "m of path behind the robot it may walk back")
      .field("walk_slack", &PT::walk_slack,
             "s: walk on only where no moving obstacle covers the path's point within this of the layer (< 0: off)")
      .field("horizon", &PT::horizon, "s searched ahead")
      .field("lead_time", &PT::lead_time, "s: the cost's waypoint is the schedule's point this far ahead")
      .field("replan_tolerance", &PT::replan_tolerance, "m off the schedule before it is searched again")
      .field("replan_period", &PT::replan_period, "s between two searches at most");
  using S = SequentialMpcOptions;
  OptionClass<S>(m, "SequentialMpcOptions",
                 "The sequential MPC (Sec. III-B-3), what `stride plan` runs. `pipeline` is replaced by the corridor's "
                 "own options in stride.plan (as the CLI plans with the options it built the corridor with).",
                 "planner/mpc/sequential_mpc.h")
      .field("lip", &S::lip, "the LIP")
      .field("mpc", &S::mpc, "MPC(i)")
      .field("solver", &S::solver, "solver (--solver)")
      .field("solve", &S::solve, "one solve")
      .field("first_foot", &S::first_foot, "the foot of the first step")
      .field("goal_tolerance", &S::goal_tolerance, "m, the goal counts as reached within this")
      .field("stuck_steps", &S::stuck_steps, "steps without progress before 'stuck'")
      .field("max_steps", &S::max_steps, "step bound, 0: from the seed path's length")
      .field("waypoint_lead", &S::waypoint_lead, "m, the cost's waypoint at most this far ahead, 0: w_{i+1}")
      .field("switch_depth", &S::switch_depth, "m inside H_{i+1} before MPC(i+1) takes over")
      .field("moving_margin", &S::moving_margin, "m added in the moving barriers (--moving-margin)")
      .field("timing", &S::timing, "the schedule along the corridor (--no-path-timing)")
      .field("pipeline", &S::pipeline, "the corridor's options (set by stride.plan from the corridor)")
      .field("replan", &S::replan, "online re-planning (--replan)");
}

void bindRunOptions(pyb::module_& m) {
  OptionClass<loop::StepTimingOptions>(m, "StepTimingOptions", "Step-timing adaptation (beyond the paper).",
                                       "loop/step_timing.h")
      .field("enabled", &loop::StepTimingOptions::enabled,
             "steps end early to keep the DCM in H_i (--fixed-step-timing: "
             "off)")
      .field("margin", &loop::StepTimingOptions::margin, "m");
  OptionClass<control::DigitSimOptions>(m, "DigitSimOptions", "The simulation loop's rates.",
                                        "control/sim/digit_simulation.h")
      .field("qp_rate", &control::DigitSimOptions::qp_rate, "Hz, the OSC-QP")
      .field("mpc_rate", &control::DigitSimOptions::mpc_rate, "Hz, the footstep MPC")
      .field("fall_height", &control::DigitSimOptions::fall_height, "m, torso height of a fall")
      .field("stand_time", &control::DigitSimOptions::stand_time, "s standing before the walk");
  pyb::class_<loop::Push>(m, "Push",
                          "A force on Digit's torso (paper Fig. 7(c)): force (N, world) for [t, t + "
                          "duration).")
      .def(pyb::init([](double t, double duration, Eigen::Vector3d force) {
             return loop::Push{t, duration, force};
           }),
           pyb::arg("t") = 0.0, pyb::arg("duration") = 0.1, pyb::arg("force") = Eigen::Vector3d::Zero().eval())
      .def_readwrite("t", &loop::Push::t)
      .def_readwrite("duration", &loop::Push::duration)
      .def_readwrite("force", &loop::Push::force)
      .def("__repr__", [](const loop::Push& p) {
        return "Push(t=" + std::to_string(p.t) + ", duration=" + std::to_string(p.duration) + ", force=[" +
               std::to_string(p.force.x()) + ", " + std::to_string(p.force.y()) + ", " + std::to_string(p.force.z()) +
               "])";
      });
  using R = loop::CorridorRunOptions;
  OptionClass<R>(m, "DigitRunOptions",
                 "Digit on the corridor, what `stride run` (--robot digit) runs: its --replan, --fixed-step-timing and "
                 "safety options set mpc.replan.enabled, step_timing.enabled and mpc.mpc's fields. `mpc.pipeline` is "
                 "replaced by the corridor's own options in stride.run_digit.",
                 "loop/corridor_run.h, digitCorridorRunOptions()", loop::digitCorridorRunOptions())
      .field("sim", &R::sim, "the loop's rates")
      .field("mpc", &R::mpc, "the MPC: the paper's with Digit's changes (digitCorridorMpcOptions)")
      .field("settle", &R::settle, "s to settle after the goal")
      .field("time_limit", &R::time_limit, "s, 0: 30 s + 4 x seed path length / 0.3 m/s")
      .field("infeasible_steps", &R::infeasible_steps, "steps without a solution before 'infeasible'")
      .field("safest_step_fallback", &R::safest_step_fallback, "failed solves: the safest step")
      .field("capture_step_fallback", &R::capture_step_fallback, "failed solves: the capture step")
      .field("safest_step_depth", &R::safest_step_depth, "m")
      .field("capture_min_lateral", &R::capture_min_lateral, "m, capture steps' lateral offset at least")
      .field("step_timing", &R::step_timing, "step-timing adaptation")
      .field("pushes", &R::pushes, "pushes on the torso (a list of Push)")
      .field("stall_time", &R::stall_time, "s without progress before a stall re-plan")
      .field("stall_progress", &R::stall_progress, "m of progress that is not a stall")
      .field("stall_min_overlap", &R::stall_min_overlap, "m, minimum overlap of a stall re-plan")
      .field("max_stalls", &R::max_stalls, "stall re-plans at most");
  OptionClass<loop::PushScheduleOptions>(m, "PushScheduleOptions", "Random pushes of Fig. 7(c) (`stride bench push`).",
                                         "loop/push_schedule.h")
      .field("max_force", &loop::PushScheduleOptions::max_force, "N per component")
      .field("duration", &loop::PushScheduleOptions::duration, "s per push")
      .field("max_gap", &loop::PushScheduleOptions::max_gap, "s between pushes at most")
      .field("first_after", &loop::PushScheduleOptions::first_after, "s before the first gap")
      .field("until", &loop::PushScheduleOptions::until, "s, pushes drawn up to here");
}

void bindMapOptions(pyb::module_& m) {
  OptionClass<MapGenOptions>(m, "MapGenOptions", "The paper's random maps (`stride gen-maps`).",
                             "planner/scene/map_generator.h")
      .field("size", &MapGenOptions::size, "m, square workspace (--size)")
      .field("coverage", &MapGenOptions::coverage, "area fraction of the obstacles (--coverage)")
      .field("coverage_tolerance", &MapGenOptions::coverage_tolerance, "of coverage")
      .field("start", &MapGenOptions::start, "m")
      .field("goal", &MapGenOptions::goal, "m")
      .field("robot_radius", &MapGenOptions::robot_radius, "m")
      .field("keepout", &MapGenOptions::keepout, "m, no obstacle this close to start or goal")
      .field("passage_clearance", &MapGenOptions::passage_clearance, "m, a path with this clearance exists")
      .field("max_attempts", &MapGenOptions::max_attempts, "regenerations of one map at most");
}

}  // namespace

void bindOptions(pyb::module_& m) {
  bindEnums(m);
  bindCorridorOptions(m);
  bindMpcOptions(m);
  bindRunOptions(m);
  bindMapOptions(m);
}

}  // namespace stride::py
