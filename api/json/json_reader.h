// Reading a JSON document field by field: each reader checks one value,
// records what is wrong with it at its JSON pointer and returns nothing, so a
// parse can go on and report every error of the document at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/geometry.h>

#include "json/error_list.h"

namespace mirsplan::api {

using json = nlohmann::json;

// One JSON object whose fields are declared up front: any other field is an
// error, so a typo like "degre" is reported instead of silently defaulting.
class ObjectReader {
 public:
  // Records an error when `value` is not an object, and one per unknown field.
  // `ignored` are further names accepted without being read (handled by the caller).
  ObjectReader(const json& value, std::string pointer, ErrorList& errors,
               std::vector<std::string> fields, const std::vector<std::string>& ignored = {});

  bool valid() const { return value_.is_object(); }
  const std::string& pointer() const { return pointer_; }
  std::string pointer_to(const std::string& key) const;
  // The field, or nullptr when it is absent (or this is not an object).
  const json* get(const std::string& key) const;
  // The same, recording an error at the field when it is absent.
  const json* require(const std::string& key) const;

 private:
  const json& value_;
  std::string pointer_;
  ErrorList& errors_;
};

struct NumberLimits {
  std::optional<double> min;  // inclusive unless min_exclusive
  bool min_exclusive = false;
  std::optional<double> max;  // inclusive
};

NumberLimits greater_than(double min);  // (min, inf)
NumberLimits at_least(double min);      // [min, inf)

// A finite number within `limits` (a document built in code may hold inf or NaN).
std::optional<double> read_number(const json& value, const std::string& pointer, ErrorList& errors,
                                  const NumberLimits& limits = {});
// An integer in [min, max]; 5.0 is accepted, 5.5, true and "5" are not.
std::optional<long long> read_integer(const json& value, const std::string& pointer,
                                      ErrorList& errors, long long min, long long max);
// A non-negative integer up to 2^64-1.
std::optional<std::uint64_t> read_unsigned(const json& value, const std::string& pointer,
                                           ErrorList& errors);
std::optional<std::string> read_string(const json& value, const std::string& pointer,
                                       ErrorList& errors);
// A name: [A-Za-z0-9_.-]{1,64}, safe in paths, URLs and logs.
std::optional<std::string> read_name(const json& value, const std::string& pointer,
                                     ErrorList& errors);
// One of `choices`; the message lists them. `what` names the kind ("method").
std::optional<std::string> read_choice(const json& value, const std::string& pointer,
                                       ErrorList& errors, const std::vector<std::string>& choices,
                                       const std::string& what);
// Records an error unless `value` is an array.
bool read_array(const json& value, const std::string& pointer, ErrorList& errors);

// [x, y, z] of finite numbers, or nullopt without recording anything: the fast
// path for large point clouds, where the pointer is only built on failure.
std::optional<Vec3> vec3_value(const json& value);
// The same, recording errors at the point (wrong shape) or the coordinate (not a finite number).
std::optional<Vec3> read_vec3(const json& value, const std::string& pointer, ErrorList& errors);

bool is_valid_name(const std::string& name);

}  // namespace mirsplan::api
