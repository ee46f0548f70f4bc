// Built scenes (hulls included) by id, in a cache of bounded size. A scene's
// hulls are built when it is uploaded; the least recently used scenes are
// evicted once the cache holds more than its limit, and the first request
// that needs an evicted scene (or one from before a restart, or from another
// replica) rebuilds it from the stored document: the same document gives the
// same hulls, so plans do not change. A cached scene is served only while
// the store still has it (another replica may delete it).
#pragma once

#include <cstddef>
#include <future>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <mirsplan/scene.h>

#include "server/store/store.h"

namespace mirsplan::server {

struct SceneCacheStats {
  std::size_t bytes = 0, limit_bytes = 0, scenes = 0;
  unsigned long hits = 0, rebuilds = 0, evictions = 0;
};

class SceneRegistry {
 public:
  // A scene larger than `limit_bytes` alone is served but never kept.
  SceneRegistry(Store& store, std::size_t limit_bytes) : store_(store), limit_(limit_bytes) {}
  void add(const std::string& id, std::shared_ptr<const Scene> scene);
  // nullptr when no such scene is stored. Concurrent requests for one
  // evicted scene share one rebuild.
  std::shared_ptr<const Scene> get(const std::string& id);
  void remove(const std::string& id);
  SceneCacheStats stats() const;

 private:
  using Built = std::shared_ptr<const Scene>;
  struct Entry {
    Built scene;
    std::size_t bytes;
    std::list<std::string>::iterator recent;  // its place in recent_
  };
  struct Rebuild {
    std::shared_future<Built> result;
    bool removed = false;  // deleted meanwhile: the result is not kept
  };
  Built rebuild(const std::string& id);
  void keep_locked(const std::string& id, Built scene);
  void drop_locked(const std::string& id);

  Store& store_;
  const std::size_t limit_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> scenes_;
  std::list<std::string> recent_;  // most recently used first
  std::map<std::string, Rebuild> rebuilding_;
  std::size_t bytes_ = 0;
  unsigned long hits_ = 0, rebuilds_ = 0, evictions_ = 0;
};

}  // namespace mirsplan::server
