// The CLI's commands, one file each, and the small argument parser they share.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mirsplan::cli {

// --name value and --flag options; positional words in order.
class Arguments {
 public:
  Arguments(int argc, char** argv);
  std::optional<std::string> value(const std::string& name);  // marks it used
  bool flag(const std::string& name);                         // marks it used
  std::string required(const std::string& name);
  long integer(const std::string& name, long fallback, long min, long max);
  const std::vector<std::string>& positional() const { return positional_; }
  // Throws UsageError naming any option no command asked for.
  void finish() const;

 private:
  std::map<std::string, std::optional<std::string>> options_;
  std::map<std::string, bool> used_;
  std::vector<std::string> positional_;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command in its two stages, with the CLI's exit codes: `parse` reads the
// options (a UsageError is printed as "mirsplan NAME: ..." and exits 2);
// `run` does the work and returns the exit code (an InputError, already
// reported where it was found, exits 2; any other exception is printed the
// same way and exits 1).
int run_command(const char* name, const std::function<void()>& parse,
                const std::function<int()>& run);

int run_plan(Arguments& args);
int run_evaluate(Arguments& args);
int run_export(Arguments& args);
int run_ports(Arguments& args);
int run_scene_gen(Arguments& args);
int run_scene_import(Arguments& args);
int run_bench(Arguments& args);
// mirsplan bench pd (cmd_bench_pd.cpp), dispatched by run_bench.
int bench_pd(Arguments& args);
// mirsplan bench evaluate (cmd_bench_evaluate.cpp): `mirsplan evaluate` end to end against bench
// pd's baseline.
int bench_evaluate(Arguments& args);
// mirsplan bench replan (cmd_bench_replan.cpp): warm re-planning after a 5 mm goal move.
int bench_replan(Arguments& args);
// mirsplan bench ingest (cmd_bench_ingest.cpp): parse, hulls, broad phase and stored text of a
// large scene, the old way and the new way.
int bench_ingest(Arguments& args);
// mirsplan bench ports (cmd_bench_ports.cpp): the port search on a real abdomen.
int bench_ports(Arguments& args);
struct Workload;
struct MethodSpec;
struct Optima;
// mirsplan bench table1 --compare A,B,... (cmd_bench_compare.cpp): Table I for
// several methods side by side, with the spread over the seeds and the gap
// to the best-known G, which it updates when a run beats it.
int compare_methods(const Workload& workload, const std::vector<MethodSpec>& methods,
                    const std::vector<std::pair<int, int>>& cells, int seeds, bool as_json,
                    Optima& optima);
// mirsplan bench optimum (cmd_bench_optimum.cpp): the exhaustive search that
// records the best-known G of each cell.
int bench_optimum(Arguments& args);

}  // namespace mirsplan::cli
