// Prometheus metrics (text exposition format 0.0.4): requests by route and
// status, request durations, and the gauges the service reads at scrape time.
#pragma once

#include <array>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace mirsplan::server {

class PlanService;
class Store;

class Metrics {
 public:
  void observe(const std::string& route, const std::string& method, int status, double seconds);
  std::string render(PlanService& plans, Store& store) const;

  static constexpr std::array<double, 11> kBuckets = {0.001, 0.005, 0.01, 0.025, 0.05, 0.1,
                                                      0.25,  0.5,   1.0,  5.0,   30.0};

 private:
  struct Histogram {
    std::array<unsigned long, kBuckets.size()> buckets{};
    unsigned long count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, unsigned long> requests_;
  std::map<std::string, Histogram> durations_;
};

}  // namespace mirsplan::server
