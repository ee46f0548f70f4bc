#include "clients/cli/bench/bench_workloads.h"

namespace mirsplan::cli {

std::optional<WorkloadFiles> workload_files(Arguments& args) {
  std::optional<std::string> scene = args.value("scene"), request = args.value("request");
  if (scene.has_value() != request.has_value())
    throw UsageError("--scene and --request go together");
  if (!scene) return std::nullopt;
  return WorkloadFiles{*scene, *request};
}

Workload workload_or_example(const std::optional<WorkloadFiles>& files) {
  return files ? load_workload(files->scene, files->request) : example_workload();
}

std::vector<Workload> example_and(const std::optional<WorkloadFiles>& files) {
  std::vector<Workload> workloads;
  workloads.push_back(example_workload());
  if (files) workloads.push_back(load_workload(files->scene, files->request));
  return workloads;
}

}  // namespace mirsplan::cli
