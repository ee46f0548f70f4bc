#include "clients/cli/bench/method_spec.h"

#include <cstdlib>

#include "clients/cli/commands.h"

namespace mirsplan::cli {
namespace {

double number(const std::string& key, const std::string& value, double min, double max) {
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !(x >= min && x <= max))
    throw UsageError("method setting " + key + "=" + value + ": expected a number from " +
                     std::to_string(min) + " to " + std::to_string(max));
  return x;
}

}  // namespace

// The one list of settings: applies each, and refuses what it does not know.
OptimizerOptions MethodSpec::apply(OptimizerOptions o) const {
  o.method = method;
  for (const auto& [key, value] : settings) {
    if (key == "max_evaluations")
      o.max_evaluations = static_cast<long>(number(key, value, 1, 1e8));
    else if (key == "restarts")
      o.restarts = static_cast<int>(number(key, value, 0, 1000));
    else if (key == "tolerance")
      o.tolerance = number(key, value, 1e-9, 1e3);
    else if (key == "time_limit_ms")
      o.time_limit_ms = number(key, value, 1, 1e9);
    else if (key == "initial" && (value == "straight" || value == "random"))
      o.initial = value == "straight" ? InitialTrajectory::straight : InitialTrajectory::random;
    else if (key == "initial")
      throw UsageError("method setting initial=" + value + ": expected straight or random");
    else
      throw UsageError("method setting '" + key +
                       "': known are max_evaluations, restarts, tolerance, time_limit_ms, initial");
  }
  return o;
}

MethodSpec parse_method_spec(const std::string& text) {
  const std::vector<std::string> parts = split(text, '/');
  if (parts.empty() || parts[0].empty()) throw UsageError("empty method in '" + text + "'");
  MethodSpec spec;
  spec.method = parts[0] == "DEFAULT" ? kDefaultMethod : parts[0];
  if (!make_optimizer(spec.method)) throw UsageError("unknown method '" + parts[0] + "'");
  spec.label = spec.method;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    if (eq == std::string::npos)
      throw UsageError("method setting '" + parts[i] + "': expected key=value");
    spec.settings.emplace_back(parts[i].substr(0, eq), parts[i].substr(eq + 1));
    spec.label += "/" + parts[i];
  }
  spec.apply({});  // checks the keys and values
  return spec;
}

std::vector<MethodSpec> parse_method_list(const std::string& list) {
  std::vector<MethodSpec> specs;
  for (const std::string& text : split(list, ',')) specs.push_back(parse_method_spec(text));
  if (specs.empty()) throw UsageError("no method given");
  return specs;
}

std::vector<Cell> parse_cells(const std::string& list) {
  std::vector<Cell> cells;
  if (list.empty()) {
    for (int steps : {50, 100, 150})
      for (int degree = 3; degree <= 7; ++degree) cells.emplace_back(degree, steps);
    return cells;
  }
  for (const std::string& text : split(list, ',')) {
    const auto x = text.find('x');
    char* end = nullptr;
    const long degree =
        x == std::string::npos ? 0 : std::strtol(text.substr(0, x).c_str(), &end, 10);
    const bool degree_ok = x != std::string::npos && *end == '\0';
    const long steps = degree_ok ? std::strtol(text.substr(x + 1).c_str(), &end, 10) : 0;
    if (!degree_ok || *end != '\0' || degree < 1 || degree > 15 || steps < 2 || steps > 10000)
      throw UsageError("cell '" + text +
                       "': expected DEGREExSTEPS, degree 1-15, steps 2-10000 (e.g. 5x100)");
    cells.emplace_back(static_cast<int>(degree), static_cast<int>(steps));
  }
  return cells;
}

}  // namespace mirsplan::cli
