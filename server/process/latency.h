// A Prometheus histogram with one label (a route, a database operation):
// thread-safe observations, rendered in the text exposition format.
#pragma once

#include <array>
#include <map>
#include <mutex>
#include <ostream>
#include <string>

namespace mirsplan::server {

class LatencyRecorder {
 public:
  static constexpr std::array<double, 11> kBuckets = {0.001, 0.005, 0.01, 0.025, 0.05, 0.1,
                                                      0.25,  0.5,   1.0,  5.0,   30.0};
  void observe(const std::string& label, double seconds);
  // # HELP/# TYPE, then name_bucket/_sum/_count per label value.
  void render(std::ostream& out, const std::string& name, const std::string& label,
              const std::string& help) const;

 private:
  struct Histogram {
    std::array<unsigned long, kBuckets.size()> buckets{};
    unsigned long count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Histogram> histograms_;
};

// Times a scope into a recorder (a store call, with its label).
class LatencyTimer {
 public:
  LatencyTimer(LatencyRecorder& recorder, const char* label);
  ~LatencyTimer();
  LatencyTimer(const LatencyTimer&) = delete;
  LatencyTimer& operator=(const LatencyTimer&) = delete;

 private:
  LatencyRecorder& recorder_;
  const char* label_;
  double start_;
};

}  // namespace mirsplan::server
