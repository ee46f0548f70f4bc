// Prometheus metrics (text exposition format 0.0.4): requests by route and
// status, request durations, and the gauges the service reads at scrape time.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "server/process/latency.h"

namespace mirsplan::server {

class Connections;
class JobService;
class SceneRegistry;
class Store;

class Metrics {
 public:
  void observe(const std::string& route, const std::string& method, int status, double seconds);
  std::string render(JobService& jobs, Store& store, const SceneRegistry& scenes,
                     const Connections& connections) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, unsigned long> requests_;
  LatencyRecorder durations_;  // by route
};

}  // namespace mirsplan::server
