#include "server/scenes/scene_registry.h"

#include <mirsplan/api/documents.h>

#include "server/process/heap.h"

namespace mirsplan::server {

void SceneRegistry::add(const std::string& id, Built scene) {
  std::lock_guard lock(mutex_);
  keep_locked(id, std::move(scene));
}

std::shared_ptr<const Scene> SceneRegistry::get(const std::string& id) {
  Built cached;
  {
    std::lock_guard lock(mutex_);
    if (const auto it = scenes_.find(id); it != scenes_.end()) {
      recent_.splice(recent_.begin(), recent_, it->second.recent);
      cached = it->second.scene;
      ++hits_;
    }
  }
  if (!cached) return rebuild(id);
  // Another replica may have deleted it: the store has the last word.
  if (store_.scene_exists(id)) return cached;
  remove(id);
  return nullptr;
}

SceneRegistry::Built SceneRegistry::rebuild(const std::string& id) {
  std::promise<Built> promise;
  {
    std::unique_lock lock(mutex_);
    if (const auto it = rebuilding_.find(id); it != rebuilding_.end()) {
      const auto result = it->second.result;
      lock.unlock();
      return result.get();  // another request is building it: share its result (or error)
    }
    rebuilding_.emplace(id, Rebuild{promise.get_future().share()});
    ++rebuilds_;
  }
  Built scene;
  try {
    // Built outside the lock: other scenes stay available meanwhile. The
    // stored document passed validation when it was uploaded.
    if (const auto stored = store_.get_scene(id))
      scene = std::make_shared<const Scene>(
          api::build_scene_from_text(api::parse_scene_text(stored->document), stored->document));
  } catch (...) {
    promise.set_exception(std::current_exception());
    std::lock_guard lock(mutex_);
    rebuilding_.erase(id);
    throw;
  }
  release_free_memory();  // the document and the parse (heap.h)
  std::lock_guard lock(mutex_);
  const auto it = rebuilding_.find(id);
  if (it->second.removed) scene = nullptr;  // deleted while it was being rebuilt
  rebuilding_.erase(it);
  if (scene) keep_locked(id, scene);
  promise.set_value(scene);
  return scene;
}

void SceneRegistry::keep_locked(const std::string& id, Built scene) {
  drop_locked(id);
  const std::size_t bytes = scene->memory_bytes();
  if (bytes > limit_) return;  // would evict everything and still not fit
  recent_.push_front(id);
  scenes_.emplace(id, Entry{std::move(scene), bytes, recent_.begin()});
  bytes_ += bytes;
  while (bytes_ > limit_) {
    const std::string oldest = recent_.back();  // a copy: dropping it frees the list's
    drop_locked(oldest);
    ++evictions_;
  }
}

void SceneRegistry::drop_locked(const std::string& id) {
  const auto it = scenes_.find(id);
  if (it == scenes_.end()) return;
  bytes_ -= it->second.bytes;
  recent_.erase(it->second.recent);
  scenes_.erase(it);
}

void SceneRegistry::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  drop_locked(id);
  if (const auto it = rebuilding_.find(id); it != rebuilding_.end()) it->second.removed = true;
}

SceneCacheStats SceneRegistry::stats() const {
  std::lock_guard lock(mutex_);
  return {bytes_, limit_, scenes_.size(), hits_, rebuilds_, evictions_};
}

}  // namespace mirsplan::server
