// The fields a plan request shares with a port search: degree, steps,
// bounding_box, probe, optimizer, engine, safety_margin and length_weight.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/planner.h>

#include "json/error_list.h"
#include "json/json_reader.h"

namespace mirsplan::api {

const char* initial_name(InitialTrajectory initial);

// The names above, for an ObjectReader's list of fields.
const std::vector<std::string>& plan_setting_fields();

struct TrajectoryAndBox {
  std::optional<int> degree;  // absent when the given degree is invalid
  bool box_valid = true;
  bool default_box = false;  // none given: the scene bounds + kDefaultBoxMargin
};

// degree, steps and bounding_box into `request`.
TrajectoryAndBox read_trajectory_and_box(const ObjectReader& reader, const Scene& scene,
                                         ErrorList& errors, PlanRequest& request);

// safety_margin, length_weight, probe, optimizer and engine into `request`;
// returns optimizer.initial.control_points when given (unchecked), else null.
const json* read_terms_probe_optimizer_engine(const ObjectReader& reader, ErrorList& errors,
                                              PlanRequest& request);

// /bounding_box (min, max); whether *box holds a valid box (both corners, min <= max).
bool read_box(const json& value, ErrorList& errors, Box* box);

// An error at `pointer` when p lies outside the box (start and goal are the
// ends of the path, which the box bounds: model item 7).
void check_inside(const std::optional<Vec3>& p, const std::string& pointer, const Box& box,
                  bool default_box, ErrorList& errors);

}  // namespace mirsplan::api
