// stride: reactive planning for bipedal robots with safe corridors and sequential MPC (Narkhede et al., RA-L 2022).
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "app/commands.h"
#include "planner/core/input_error.h"

namespace {

using namespace stride::app;

/// Every subcommand, in the order --help lists them: its parent ("" or "bench"), name, one-line help and the
/// function that registers its options and returns its runner (app/commands.h).
struct Command {
  const char* parent;
  const char* name;
  const char* help;
  Runner (*add)(CLI::App&);
};

const Command kCommands[] = {
    {"", "corridor", "RRT* seed path and safe corridor (Algorithm 1) for a scene", addCorridor},
    {"", "render", "render a scene (and its corridor) to PNG, headless (OSMesa)", addRender},
    {"", "run", "Digit (default) or the LIP walking the safe corridor, headless: report, plots, MP4 / PNG", addRun},
    {"", "gen-maps",
     "generate scene sets: the paper's random maps (600 by default) or Fig. 7-class rooms with crossing discs",
     addGenMaps},
    {"", "plan", "seed path, corridor and sequential MPC (LIP closed loop) for a scene", addPlan},
    {"", "walk", "Digit walks a velocity command (OSC-QP + LIP MPC, MuJoCo), headless", addWalk},
    {"", "gui", "the interactive GUI: edit scenes, step through the corridor, run (GLFW)", addGui},
    {"bench", "corridor", "corridor construction over a folder of maps", addBenchCorridor},
    {"bench", "render", "ms per frame of the headless render + encode path", addBenchRender},
    {"bench", "mpc", "sequential MPC over a folder of maps (paper Fig. 5)", addBenchMpc},
    {"bench", "push", "Digit push recovery on a scene's corridor (paper Fig. 7(c))", addBenchPush},
    {"bench", "digit", "Digit and its LIP plan through every scene of a folder or list", addBenchDigit},
    {"bench", "merge", "the report of a bench from its shards' --items folders (docs/cluster.md)", addBenchMerge},
    {"bench", "qp", "dense OSC-sized QP solver, warm and cold (400 Hz loop)", addBenchQp},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stride: safe-corridor planning and sequential MPC for bipedal robots"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows every option's default (inherited by subcommands)
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (results go to docs/RESULTS.md)");
  bench->require_subcommand(1);
  std::map<CLI::App*, Runner> runners;
  for (const Command& c : kCommands) {
    CLI::App* parent = std::string(c.parent) == "bench" ? bench : &app;
    CLI::App* cmd = parent->add_subcommand(c.name, c.help);
    runners[cmd] = c.add(*cmd);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  try {
    for (auto& [cmd, run] : runners)
      if (cmd->parsed()) return run();
  } catch (const stride::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kFailure;
  }
  return kFailure;
}
