#pragma once
// The stride subcommands (listed in app/main.cpp's command table). Each add* registers its options on the CLI11
// subcommand and returns its runner, which executes it and returns the process exit code (ExitCode).
#include <CLI/CLI.hpp>
#include <functional>

#include "planner/core/input_error.h"

namespace stride::app {

/// The exit codes of every command, documented for users in README.md.
enum ExitCode {
  kOk = 0,        ///< done; for runs and benches: the outcome is in the report
  kFailure = 1,   ///< an internal error (a bug or an exhausted resource), printed as "error: ..."
  kBadInput = 2,  ///< bad input: a malformed or unreadable file or option (named with the field), an unwritable output
  kNoResult =
      3,  ///< no result: no seed path or corridor, an unreachable goal, a run or plan that did not reach the goal
};

using Runner = std::function<int()>;

Runner addCorridor(CLI::App& app);
Runner addGenMaps(CLI::App& app);
Runner addBenchCorridor(CLI::App& bench);
Runner addRender(CLI::App& app);
Runner addRun(CLI::App& app);
Runner addBenchRender(CLI::App& bench);
Runner addPlan(CLI::App& app);
Runner addBenchMpc(CLI::App& bench);
Runner addWalk(CLI::App& app);
Runner addBenchPush(CLI::App& bench);
Runner addBenchDigit(CLI::App& bench);
Runner addBenchQp(CLI::App& bench);
Runner addBenchMerge(CLI::App& bench);
Runner addGui(CLI::App& app);

}  // namespace stride::app
