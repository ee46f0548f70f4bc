// Built scenes (hulls included) by id. A scene's hulls are built once, when
// it is uploaded; after a restart, or on another replica, the first request
// that needs a scene rebuilds it from the stored document. A cached scene is
// served only while the store still has it (another replica may delete it).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <mirsplan/scene.h>

#include "server/store.h"

namespace mirsplan::server {

class SceneRegistry {
 public:
  explicit SceneRegistry(Store& store) : store_(store) {}
  void add(const std::string& id, std::shared_ptr<const Scene> scene);
  // nullptr when no such scene is stored.
  std::shared_ptr<const Scene> get(const std::string& id);
  void remove(const std::string& id);

 private:
  Store& store_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Scene>> scenes_;
  std::set<std::string>
      deleted_;  // ids are never reused: a rebuild in flight must not bring one back
};

}  // namespace mirsplan::server
