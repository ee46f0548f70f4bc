#include "server/store/change_feed.h"

namespace mirsplan::server {

ChangeFeed::Watch::Watch(ChangeFeed& feed, std::string plan_id)
    : feed_(feed), id_(std::move(plan_id)) {
  std::lock_guard lock(feed_.mutex_);
  Watched& w = feed_.watched_[id_];
  ++w.watchers;
  seen_ = w.version + feed_.epoch_;
}

ChangeFeed::Watch::~Watch() {
  std::lock_guard lock(feed_.mutex_);
  const auto it = feed_.watched_.find(id_);
  if (--it->second.watchers == 0) feed_.watched_.erase(it);
}

void ChangeFeed::Watch::wait(Clock::time_point until) {
  std::unique_lock lock(feed_.mutex_);
  const Watched& w = feed_.watched_.at(id_);  // held by this watch
  feed_.changed_.wait_until(lock, until, [&] { return w.version + feed_.epoch_ != seen_; });
  seen_ = w.version + feed_.epoch_;
}

void ChangeFeed::plan_changed(const std::string& plan_id) {
  {
    std::lock_guard lock(mutex_);
    const auto it = watched_.find(plan_id);
    if (it == watched_.end()) return;
    ++it->second.version;
  }
  changed_.notify_all();
}

void ChangeFeed::work_queued() {
  {
    std::lock_guard lock(mutex_);
    work_ = true;
  }
  changed_.notify_all();
}

bool ChangeFeed::wait_for_work(Clock::time_point until) {
  std::unique_lock lock(mutex_);
  const std::uint64_t epoch = epoch_;
  const bool work = changed_.wait_until(lock, until, [&] { return work_ || epoch_ != epoch; });
  work_ = false;
  return work;
}

void ChangeFeed::wake_all() {
  {
    std::lock_guard lock(mutex_);
    ++epoch_;
  }
  changed_.notify_all();
}

}  // namespace mirsplan::server
