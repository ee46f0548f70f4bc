// The api harnesses' checks beyond "no crash": specs compared bit for bit,
// and documents that survive being written and read again.
#pragma once

#include <cstring>
#include <string>

#include <mirsplan/api/documents.h>

#include "fuzz_support.h"

namespace mirsplan::fuzz {

// Same bits: the wire keeps -0 and +0 apart, so a round trip must too.
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same_spec(const SceneSpec& a, const SceneSpec& b) {
  if (a.name != b.name || a.coordinate_system != b.coordinate_system ||
      a.objects.size() != b.objects.size())
    return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec &x = a.objects[i], &y = b.objects[i];
    if (x.name != y.name || !same_bits(x.stiffness, y.stiffness) ||
        x.max_penetration.has_value() != y.max_penetration.has_value() ||
        (x.max_penetration && !same_bits(*x.max_penetration, *y.max_penetration)) ||
        x.parts.size() != y.parts.size())
      return false;
    for (std::size_t j = 0; j < x.parts.size(); ++j) {
      const auto &p = x.parts[j].points, &q = y.parts[j].points;
      if (p.size() != q.size()) return false;
      for (std::size_t k = 0; k < p.size(); ++k)
        for (int c = 0; c < 3; ++c)
          if (!same_bits(p[k][c], q[k][c])) return false;
    }
  }
  return true;
}

// A request parsed, written back and parsed again must write the same
// document: what the server stores is what it ran. `write` is the *_to_json.
template <typename Parse, typename Write>
void expect_stable_round_trip(const api::json& first, Parse&& parse, Write&& write,
                              const char* what) {
  const std::string text = first.dump();
  api::json again;
  try {
    again = write(parse(api::parse_json_text(text)));
  } catch (const api::ValidationError& e) {
    finding(std::string(what) + ": its own output is rejected: " + api::format_errors(e.errors()) +
            "\n" + text);
  }
  if (again.dump() != text)
    finding(std::string(what) + ": the round trip changed the document:\n" + text + "\n" +
            again.dump());
}

}  // namespace mirsplan::fuzz
