// augplan — resources shared by every run (episode) of one process: worlds, loaded maps, network
// sessions. `augplan run --episodes N` builds the graph N times with N seeds; a stage that
// constructs something expensive that does not depend on the seed takes it from here instead of
// building it again, so that episode 2..N pay only for what actually differs.
//
// Contract for stage authors:
//  * shared(): an immutable object (std::shared_ptr<const T>), built once per (kind, key) by
//    `make` and handed to every caller; it must not depend on the run's seed, and readers must
//    treat it as read-only (thread-safe const methods).
//  * exclusive(): a mutable object one stage uses at a time (e.g. a cv::dnn::Net, which is not
//    thread-safe); released objects are reused by the next caller with the same key, concurrent
//    callers get instances of their own. Its observable results must not depend on its history.
//  * The key must name everything the object is built from; resource_key() gives a canonical
//    text of a stage's parameters (files by path, size and modification time).
// Objects live until the process ends (or clear()); the process cache is never destroyed, so
// that no plugin code runs during static destruction.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "augplan/params.hpp"

namespace augplan {

class ResourceCache {
 public:
  /// The cache of this process (one per process, shared by every plugin).
  static ResourceCache& process();

  template <typename T, typename Make>
  std::shared_ptr<const T> shared(const std::string& kind, const std::string& key, Make&& make) {
    auto p = find_or_build(kind, key, typeid(T).name(),
                           [&]() -> std::shared_ptr<const void> { return std::shared_ptr<const T>(make()); });
    return std::static_pointer_cast<const T>(p);
  }

  template <typename T, typename Make>
  std::shared_ptr<T> exclusive(const std::string& kind, const std::string& key, Make&& make) {
    auto p = take_or_build(kind, key, typeid(T).name(), [&]() -> std::shared_ptr<void> { return std::shared_ptr<T>(make()); });
    // The caller's handle gives the object back to the pool when the last copy goes.
    T* raw = static_cast<T*>(p.get());
    return std::shared_ptr<T>(raw, [w = std::weak_ptr<Impl>(impl_), kind, key, p = std::move(p)](T*) mutable {
      give_back(w, kind, key, std::move(p));
    });
  }

  struct Counts {
    std::size_t builds = 0;  // objects made
    std::size_t reuses = 0;  // calls answered without making one
  };
  Counts counts(const std::string& kind) const;
  /// Every kind asked for so far, sorted by name.
  std::vector<std::pair<std::string, Counts>> all_counts() const;
  /// Drops every cached object (handles already given out stay valid).
  void clear();

  ResourceCache();
  ~ResourceCache();
  ResourceCache(const ResourceCache&) = delete;
  ResourceCache& operator=(const ResourceCache&) = delete;

 private:
  std::shared_ptr<const void> find_or_build(const std::string& kind, const std::string& key, const char* type,
                                            const std::function<std::shared_ptr<const void>()>& make);
  std::shared_ptr<void> take_or_build(const std::string& kind, const std::string& key, const char* type,
                                      const std::function<std::shared_ptr<void>()>& make);
  struct Impl;
  static void give_back(const std::weak_ptr<Impl>& impl, const std::string& kind, const std::string& key,
                        std::shared_ptr<void> object);
  std::shared_ptr<Impl> impl_;
};

/// Canonical text of every parameter (name=value, sorted by name); a string that names an
/// existing regular file also carries its size and modification time, so that a file rewritten
/// between runs is a new resource.
std::string resource_key(const Params& params);

}  // namespace augplan
