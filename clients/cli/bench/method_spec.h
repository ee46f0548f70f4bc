// Methods as the bench commands name them: an optimiser with optional
// settings, "NAME[/key=value...]", e.g. "nelder-mead/max_evaluations=40000/restarts=50".
// DEFAULT names the default method. Cells as "DEGREExSTEPS[,...]".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <mirsplan/optimizer.h>

namespace mirsplan::cli {

struct MethodSpec {
  std::string label;  // as given, DEFAULT resolved
  std::string method;
  std::vector<std::pair<std::string, std::string>> settings;
  // The request's optimiser options with this method and settings applied.
  OptimizerOptions apply(OptimizerOptions options) const;
};

// Throws UsageError for an unknown method, key or a bad value.
MethodSpec parse_method_spec(const std::string& text);
std::vector<MethodSpec> parse_method_list(const std::string& list);  // comma-separated

using Cell = std::pair<int, int>;  // degree, steps
// Table I's cells (degree 3-7 x 50/100/150 steps) when `list` is empty.
std::vector<Cell> parse_cells(const std::string& list);

}  // namespace mirsplan::cli
