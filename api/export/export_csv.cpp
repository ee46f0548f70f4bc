// The trace of a plan as CSV (plan_export.h).
#include <string>

#include <nlohmann/json.hpp>

#include <mirsplan/api/plan_export.h>

namespace mirsplan::api {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its
// quotes doubled. Object names ([A-Za-z0-9_.-]) never need it.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The shortest text that reads back as the same double (as the JSON documents write it).
void number(std::string& out, double value) {
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

}  // namespace

std::string trace_csv(const PlanExport& plan, const Scene& scene) {
  std::string out = "u,tip_x,tip_y,tip_z";
  for (const Object& object : scene.objects()) out += "," + field("pd_" + object.name);
  out += "\r\n";
  for (const TraceSample& sample : plan.trace) {
    if (sample.u) number(out, *sample.u);  // empty for explicit tips
    for (int k = 0; k < 3; ++k) out += ',', number(out, sample.tip[k]);
    for (double depth : sample.pd_by_object) out += ',', number(out, depth);
    out += "\r\n";
  }
  return out;
}

}  // namespace mirsplan::api
