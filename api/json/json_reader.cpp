#include "json/json_reader.h"

#include <algorithm>
#include <cmath>

#include "json/json_pointer.h"
#include "json/message_text.h"

namespace mirsplan::api {

namespace {

std::string allowed_list(const std::vector<std::string>& fields) {
  return fields.empty() ? std::string("none") : quoted_list(fields);
}

// The integer value of an integral JSON number, as a double for range checks.
bool integral_value(const json& value, double* out) {
  if (value.is_number_integer()) {
    *out = value.get<double>();
    return true;
  }
  const double d = value.get<double>();
  if (!std::isfinite(d) || std::floor(d) != d) return false;
  *out = d;
  return true;
}

}  // namespace

ObjectReader::ObjectReader(const json& value, std::string pointer, ErrorList& errors,
                           std::vector<std::string> fields, const std::vector<std::string>& ignored)
    : value_(value), pointer_(std::move(pointer)), errors_(errors) {
  if (!value_.is_object()) {
    errors_.add(pointer_, "must be an object");
    return;
  }
  std::vector<std::string> accepted = std::move(fields);
  accepted.insert(accepted.end(), ignored.begin(), ignored.end());
  for (const auto& member : value_.items()) {
    if (std::find(accepted.begin(), accepted.end(), member.key()) == accepted.end()) {
      errors_.add(pointer_to(member.key()),
                  "unknown field; allowed here: " + allowed_list(accepted));
    }
  }
}

std::string ObjectReader::pointer_to(const std::string& key) const {
  return child_pointer(pointer_, key);
}

const json* ObjectReader::get(const std::string& key) const {
  if (!value_.is_object()) return nullptr;
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

const json* ObjectReader::require(const std::string& key) const {
  const json* field = get(key);
  // A non-object already has its error; do not add one per missing field.
  if (field == nullptr && value_.is_object()) errors_.add(pointer_to(key), "is required");
  return field;
}

NumberLimits greater_than(double min) {
  NumberLimits limits;
  limits.min = min;
  limits.min_exclusive = true;
  return limits;
}

NumberLimits at_least(double min) {
  NumberLimits limits;
  limits.min = min;
  return limits;
}

std::optional<double> read_number(const json& value, const std::string& pointer, ErrorList& errors,
                                  const NumberLimits& limits) {
  if (!value.is_number()) {
    errors.add(pointer, "must be a number");
    return std::nullopt;
  }
  const double d = value.get<double>();
  if (!std::isfinite(d)) {
    errors.add(pointer, "must be a finite number");
    return std::nullopt;
  }
  if (limits.min && (limits.min_exclusive ? d <= *limits.min : d < *limits.min)) {
    errors.add(pointer, std::string("must be ") +
                            (limits.min_exclusive ? "greater than " : "at least ") +
                            format_number(*limits.min) + " (got " + format_number(d) + ")");
    return std::nullopt;
  }
  if (limits.max && d > *limits.max) {
    errors.add(pointer,
               "must be at most " + format_number(*limits.max) + " (got " + format_number(d) + ")");
    return std::nullopt;
  }
  return d;
}

std::optional<long long> read_integer(const json& value, const std::string& pointer,
                                      ErrorList& errors, long long min, long long max) {
  if (!value.is_number()) {
    errors.add(pointer, "must be an integer");
    return std::nullopt;
  }
  double d = 0;
  if (!integral_value(value, &d)) {
    errors.add(pointer, std::isfinite(value.get<double>()) ? "must be an integer"
                                                           : "must be a finite number");
    return std::nullopt;
  }
  // Compared as doubles so that huge values cannot overflow a conversion.
  if (d < static_cast<double>(min) || d > static_cast<double>(max)) {
    errors.add(pointer, "must be an integer from " + std::to_string(min) + " to " +
                            std::to_string(max) + " (got " + format_number(d) + ")");
    return std::nullopt;
  }
  return value.is_number_float() ? static_cast<long long>(d) : value.get<long long>();
}

std::optional<std::uint64_t> read_unsigned(const json& value, const std::string& pointer,
                                           ErrorList& errors) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  double d = 0;
  // 2^64 is exact as a double; anything from there on does not fit.
  if (!value.is_number() || !integral_value(value, &d) || d < 0 || d >= 18446744073709551616.0) {
    errors.add(pointer, "must be a non-negative integer (at most 18446744073709551615)");
    return std::nullopt;
  }
  return value.is_number_integer() ? static_cast<std::uint64_t>(value.get<long long>())
                                   : static_cast<std::uint64_t>(d);
}

std::optional<std::string> read_string(const json& value, const std::string& pointer,
                                       ErrorList& errors) {
  if (!value.is_string()) {
    errors.add(pointer, "must be a string");
    return std::nullopt;
  }
  return value.get<std::string>();
}

bool is_valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
  });
}

std::optional<std::string> read_name(const json& value, const std::string& pointer,
                                     ErrorList& errors) {
  std::optional<std::string> name = read_string(value, pointer, errors);
  if (name && !is_valid_name(*name)) {
    errors.add(pointer, "must match [A-Za-z0-9_.-]{1,64}");
    return std::nullopt;
  }
  return name;
}

std::optional<std::string> read_choice(const json& value, const std::string& pointer,
                                       ErrorList& errors, const std::vector<std::string>& choices,
                                       const std::string& what) {
  std::optional<std::string> name = read_string(value, pointer, errors);
  if (name && std::find(choices.begin(), choices.end(), *name) == choices.end()) {
    // The given name is not echoed: it may be arbitrarily long or odd.
    errors.add(pointer, "unknown " + what + "; valid: " + quoted_list(choices));
    return std::nullopt;
  }
  return name;
}

bool read_array(const json& value, const std::string& pointer, ErrorList& errors) {
  if (value.is_array()) return true;
  errors.add(pointer, "must be an array");
  return false;
}

std::optional<Vec3> vec3_value(const json& value) {
  if (!value.is_array() || value.size() != 3) return std::nullopt;
  Vec3 p;
  for (int i = 0; i < 3; ++i) {
    const json& c = value[static_cast<std::size_t>(i)];
    if (!c.is_number()) return std::nullopt;
    p[i] = c.get<double>();
    if (!std::isfinite(p[i])) return std::nullopt;
  }
  return p;
}

std::optional<Vec3> read_vec3(const json& value, const std::string& pointer, ErrorList& errors) {
  if (std::optional<Vec3> p = vec3_value(value)) return p;
  if (!value.is_array()) {
    errors.add(pointer, "must be an array of 3 numbers [x, y, z]");
  } else if (value.size() != 3) {
    errors.add(pointer, "has " + std::to_string(value.size()) +
                            " values, a point needs exactly 3 [x, y, z]");
  } else {
    for (std::size_t i = 0; i < 3; ++i) read_number(value[i], child_pointer(pointer, i), errors);
  }
  return std::nullopt;
}

}  // namespace mirsplan::api
