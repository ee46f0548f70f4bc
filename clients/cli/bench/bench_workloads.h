// The workload options the bench commands share: --scene S --request R name
// one more scene with its plan request; without them the shipped example runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clients/cli/commands.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {

struct WorkloadFiles {
  std::string scene, request;
};

// Reads --scene and --request: both or neither (UsageError otherwise).
std::optional<WorkloadFiles> workload_files(Arguments& args);
// The named workload (validated, InputError on failure), else the example.
Workload workload_or_example(const std::optional<WorkloadFiles>& files);
// The example, then the named workload if any.
std::vector<Workload> example_and(const std::optional<WorkloadFiles>& files);

}  // namespace mirsplan::cli
