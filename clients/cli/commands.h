// The CLI's everyday commands, one file each, and the small argument parser
// they share with the benchmarks (bench/bench.h).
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

// The pieces of a list such as "a,b,c" between separators, empty ones too.
std::vector<std::string> split(const std::string& text, char separator);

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
int run_fidelity(Arguments& args);
int run_ports(Arguments& args);
int run_scene_gen(Arguments& args);
int run_scene_import(Arguments& args);

}  // namespace mirsplan::cli
