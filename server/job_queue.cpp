#include "server/job_queue.h"

#include <algorithm>

namespace mirsplan::server {

bool InProcessQueue::try_push(const std::string& plan_id) {
  {
    std::lock_guard lock(mutex_);
    if (closed_ || jobs_.size() >= limit_) return false;
    jobs_.push_back(plan_id);
  }
  ready_.notify_one();
  return true;
}

std::optional<std::string> InProcessQueue::pop() {
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [&] { return closed_ || !jobs_.empty(); });
  if (closed_) return std::nullopt;
  std::string id = std::move(jobs_.front());
  jobs_.pop_front();
  return id;
}

bool InProcessQueue::remove(const std::string& plan_id) {
  std::lock_guard lock(mutex_);
  const auto it = std::find(jobs_.begin(), jobs_.end(), plan_id);
  if (it == jobs_.end()) return false;
  jobs_.erase(it);
  return true;
}

std::size_t InProcessQueue::size() const {
  std::lock_guard lock(mutex_);
  return jobs_.size();
}

std::deque<std::string> InProcessQueue::close() {
  std::deque<std::string> left;
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    left.swap(jobs_);
  }
  ready_.notify_all();
  return left;
}

}  // namespace mirsplan::server
