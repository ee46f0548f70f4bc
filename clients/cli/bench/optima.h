// The best-known G of each Table I cell of one scene and request, kept under
// tests/bench/optima/ (one JSON file each) so the benchmarks can report every
// method's gap to it. Any run that beats a stored value replaces it.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan::cli {

struct Workload;

struct CellOptimum {
  double cost = 0.0;
  std::vector<Vec3> control_points;  // all degree+1
  std::string method;                // what found it, with its settings
};

struct Optima {
  std::string path;         // the file it came from and goes back to
  std::string workload;     // what it was measured on (the workload's label)
  std::string fingerprint;  // of the scene and the request's fixed fields
  std::map<std::pair<int, int>, CellOptimum> cells;  // (degree, steps)
  std::vector<std::string> searches;                 // what bench optimum ran on it, and how long
  const CellOptimum* find(int degree, int steps) const;
};

// The folder of the optima files: $MIRSPLAN_OPTIMA_DIR, else tests/bench/optima
// under the current directory (the checkout, as the README runs the benches).
std::string optima_dir();
// The workload's file in `dir`; empty when it has none yet. Throws
// std::runtime_error when the file is unreadable or belongs to another
// scene or request (a changed fingerprint).
Optima load_optima(const Workload& workload, const std::string& dir);
// Takes the result if it beats the stored cell (or the cell has none);
// true when it did. A beaten stored value is reported on stderr.
bool offer_optimum(Optima& optima, int degree, int steps, double cost,
                   const std::vector<Vec3>& control_points, const std::string& method);
void save_optima(const Optima& optima);

}  // namespace mirsplan::cli
