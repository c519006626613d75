// stride bench merge DIR... [-o results.json] [--png plot.png] [--csv rows.csv] [--partial]
// The report of a bench from the --items folders of its shards (app/bench_merge.h): the same tables, JSON and plot
// as one run of the whole bench, with nothing run again. Missing items are an error (exit 3, naming the first ones)
// unless --partial, which assembles what is there and says how much is missing.
#include <cstdio>
#include <map>
#include <memory>

#include "app/bench_merge.h"
#include "app/cli_common.h"
#include "app/commands.h"

namespace stride::app {

Runner addBenchMerge(CLI::App& cmd) {
  struct Args {
    std::vector<std::string> dirs;
    BenchOutputs out;
    bool partial = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("dirs", args->dirs, "--items folders of the bench's shards (one bench, one set of options)")
      ->required();
  cmd.add_option("-o,--out", args->out.json, "results JSON, as the bench's -o")->check(writableOutput());
  cmd.add_option("--png", args->out.png, "the bench's plot, as its --png")->check(writableOutput());
  cmd.add_option("--csv", args->out.csv, "per-item rows, as bench corridor's --csv")->check(writableOutput());
  cmd.add_flag("--partial", args->partial, "assemble the items that are there when some are missing");
  addQuietFlag(cmd, args->out.quiet,
               "no table (bench push and digit; corridor and mpc print theirs always, as they do)");
  return [args]() {
    const bench::BenchItemSet set = bench::readBenchItems(args->dirs);
    const std::vector<size_t> missing = set.missing();
    const std::string bench = set.key["bench"].get<std::string>();
    if (!missing.empty()) {
      std::string first;
      for (size_t k = 0; k < missing.size() && k < 8; ++k) first += (k ? ", " : "") + std::to_string(missing[k]);
      std::fprintf(stderr, "bench merge: %zu of %zu %s items missing (%s%s)%s\n", missing.size(), set.results.size(),
                   bench.c_str(), first.c_str(), missing.size() > 8 ? ", ..." : "",
                   args->partial ? "" : "; rerun their shards, or give --partial");
      if (!args->partial) return static_cast<int>(kNoResult);
    }
    using Assembler = int (*)(const bench::BenchItemSet&, const BenchOutputs&);
    const std::map<std::string, Assembler> assemblers = {{"push", assembleBenchPush},
                                                         {"digit", assembleBenchDigit},
                                                         {"mpc", assembleBenchMpc},
                                                         {"corridor", assembleBenchCorridor},
                                                         {"render", assembleBenchRender}};
    const auto it = assemblers.find(bench);
    if (it == assemblers.end()) throw InputError(set.folders.front(), "key.bench", "unknown bench \"" + bench + "\"");
    return it->second(set, args->out);
  };
}

}  // namespace stride::app
