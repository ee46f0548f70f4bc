#include "server/scene_registry.h"

#include <mirsplan/api/documents.h>

namespace mirsplan::server {

void SceneRegistry::add(const std::string& id, std::shared_ptr<const Scene> scene) {
  std::lock_guard lock(mutex_);
  scenes_[id] = std::move(scene);
}

std::shared_ptr<const Scene> SceneRegistry::get(const std::string& id) {
  {
    std::shared_ptr<const Scene> cached;
    {
      std::lock_guard lock(mutex_);
      if (deleted_.count(id)) return nullptr;
      if (const auto it = scenes_.find(id); it != scenes_.end()) cached = it->second;
    }
    if (cached) {
      // Another replica may have deleted it: the store has the last word.
      if (store_.scene_exists(id)) return cached;
      remove(id);
      return nullptr;
    }
  }
  const auto stored = store_.get_scene(id);
  if (!stored) return nullptr;
  // Built outside the lock: other scenes stay available meanwhile. The stored
  // document passed validation when it was uploaded.
  auto scene = std::make_shared<const Scene>(
      api::build_scene_from_text(api::parse_scene_text(stored->document), stored->document));
  std::lock_guard lock(mutex_);
  if (deleted_.count(id)) return nullptr;  // deleted while it was being rebuilt
  return scenes_.emplace(id, std::move(scene)).first->second;
}

void SceneRegistry::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  scenes_.erase(id);
  deleted_.insert(id);
}

}  // namespace mirsplan::server
