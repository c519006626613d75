#pragma once
// The options that several subcommands share, each defined once here: its name, its check and the first words of
// its help (every default shows in --help: app/main.cpp captures them all); a command adds what the option means
// for it.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <utility>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "planner/corridor/seed_path.h"

namespace stride::app {

/// -q, --quiet: nothing on stderr (progress) or stdout (summary); `omits` says what the command then leaves out.
inline CLI::Option* addQuietFlag(CLI::App& cmd, bool& quiet, const std::string& omits = "no progress or summary") {
  return cmd.add_flag("-q,--quiet", quiet, omits);
}

/// --seed S: the random seed of `what` (RRT*, pushes, moving obstacles, ...).
inline CLI::Option* addSeedOption(CLI::App& cmd, unsigned& seed, const std::string& what = "RRT*") {
  return cmd.add_option("--seed", seed, "random seed: " + what);
}

/// --seed-path rrtstar|thetastar: the seed path's search (SeedPathOptions::method, docs/corridor.md); parsed by
/// parseSeedPathOption. Sets `method` to the library's default first.
inline CLI::Option* addSeedPathOption(CLI::App& cmd, std::string& method) {
  method = toString(SeedPathOptions{}.method);
  return cmd.add_option("--seed-path", method, "seed path search: rrtstar (OMPL's RRT*, the paper's) or thetastar "
                        "(Theta* on a grid: complete, proves an unreachable goal)")
      ->check(CLI::IsMember({"rrtstar", "thetastar"}))
      ->capture_default_str();
}

/// --jobs N (1..64): worker threads; `what` says what runs in parallel and whether the results depend on it.
inline CLI::Option* addJobsOption(CLI::App& cmd, int& jobs, const std::string& what) {
  return cmd.add_option("--jobs", jobs, "worker threads: " + what)->check(CLI::Range(1, 64));
}

/// --model FILE: the Digit MJCF; empty means assets/digit/digit.xml (defaultDigitModelPath()).
inline CLI::Option* addDigitModelOption(CLI::App& cmd, std::string& model) {
  return cmd.add_option("--model", model, "the Digit MJCF (default assets/digit/digit.xml)");
}

/// --solver fast|ipopt: the MPC solver, our SQP or Ipopt (the reference); parsed by parseSolverOption.
inline CLI::Option* addSolverOption(CLI::App& cmd, std::string& solver) {
  return cmd.add_option("--solver", solver, "MPC solver: fast (our SQP) or ipopt (the reference)")
      ->check(CLI::IsMember({"fast", "ipopt"}));
}

/// --replan: online re-planning of the corridor (Remark 1 rewiring, else Algorithm 1; beyond the paper) when
/// `when` (the output or the COM leaves the current polytope).
inline CLI::Option* addReplanFlag(CLI::App& cmd, bool& replan, const std::string& when) {
  return cmd.add_flag("--replan", replan, "re-plan the corridor online (beyond the paper) when " + when);
}

/// --safety-margin M (m, in [0, 1)): CorridorPipelineOptions::safety_margin, added to the robot radius for the
/// corridor and the MPC's moving barriers (`who`: the robot it applies to).
inline CLI::Option* addSafetyMarginOption(CLI::App& cmd, double& margin, const std::string& who) {
  return cmd.add_option("--safety-margin", margin, who + "m added to the robot radius for the corridor and the MPC")
      ->check(CLI::Range(0.0, 0.999));
}

/// --size WxH of an image, frame or window (`what`); parsed by parseSize.
inline CLI::Option* addSizeOption(CLI::App& cmd, std::string& size, const std::string& what) {
  return cmd.add_option("--size", size, what + " size WxH (even W, H in 16..8192)");
}

/// The check of every output option: the file `suffix` appended to the option's value can be created (checkWritable:
/// a probe file beside it), tested while the options are parsed, so that a bad path (a missing folder, no
/// permission) fails with exit 2, naming the option and the path, before any work.
inline CLI::Validator writableOutput(const std::string& suffix = "") {
  return CLI::Validator(
      [suffix](std::string& path) -> std::string {
        try {
          checkWritable(path + suffix);
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      suffix.empty() ? "FILE" : "PREFIX");
}

/// "1280x720" -> (1280, 720); sizes must be in 16..8192 and even (H.264 with yuv420p needs even sizes).
inline std::pair<int, int> parseSize(const std::string& s) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 ||
      h % 2)
    throw InputError("", "--size", "expected WxH with even W, H in 16..8192, got \"" + s + "\"");
  return {w, h};
}

/// --gl osmesa|egl|auto: the OpenGL backend of headless rendering (render/gl_backend.h); chosen by chooseGlOption.
inline CLI::Option* addGlOption(CLI::App& cmd, std::string& gl) {
  return cmd.add_option("--gl", gl, "OpenGL backend: auto (EGL on a GPU when the machine has one, else OSMesa), "
                        "osmesa (software), egl (a GPU, else Mesa's software EGL; fails when EGL is unavailable)")
      ->check(CLI::IsMember({"osmesa", "egl", "auto"}));
}

/// --shard K/N for the benches: run only the items i with i % N == K - 1 (bench::pendingItems in bench/items.h).
inline CLI::Option* addShardOption(CLI::App& cmd, std::string& spec) {
  return cmd.add_option("--shard", spec,
                        "K/N: run only the K-th of N shares of the items (K = 1..N; item i in share i % N + 1); "
                        "default: the Slurm array task or Kubernetes indexed Job (docs/cluster.md), else all");
}

/// --items DIR for the benches (bench/items.h): each `noun` (trial, scene, map) stored when done; a rerun takes
/// the stored ones (resume); a run with all stored, or `stride bench merge DIR...`, assembles the shards' report.
inline CLI::Option* addItemsOption(CLI::App& cmd, std::string& dir, const std::string& noun) {
  return cmd.add_option("--items", dir,
                        "folder of per-" + noun + " results: each " + noun +
                            " stored when done; a rerun takes the stored ones (resume); a run with all stored, or "
                            "`stride bench merge DIR...`, assembles the shards' report");
}

}  // namespace stride::app
