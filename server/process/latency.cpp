#include "server/process/latency.h"

#include <chrono>

namespace mirsplan::server {
namespace {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void LatencyRecorder::observe(const std::string& label, double seconds) {
  std::lock_guard lock(mutex_);
  Histogram& h = histograms_[label];
  for (std::size_t i = 0; i < kBuckets.size(); ++i)
    if (seconds <= kBuckets[i]) ++h.buckets[i];
  ++h.count;
  h.sum += seconds;
}

void LatencyRecorder::render(std::ostream& out, const std::string& name, const std::string& label,
                             const std::string& help) const {
  std::lock_guard lock(mutex_);
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " histogram\n";
  for (const auto& [value, h] : histograms_) {
    const std::string tag = label + "=\"" + value + "\"";
    for (std::size_t i = 0; i < kBuckets.size(); ++i)
      out << name << "_bucket{" << tag << ",le=\"" << kBuckets[i] << "\"} " << h.buckets[i] << "\n";
    out << name << "_bucket{" << tag << ",le=\"+Inf\"} " << h.count << "\n";
    out << name << "_sum{" << tag << "} " << h.sum << "\n";
    out << name << "_count{" << tag << "} " << h.count << "\n";
  }
}

LatencyTimer::LatencyTimer(LatencyRecorder& recorder, const char* label)
    : recorder_(recorder), label_(label), start_(monotonic_seconds()) {}

LatencyTimer::~LatencyTimer() { recorder_.observe(label_, monotonic_seconds() - start_); }

}  // namespace mirsplan::server
