#include "augplan/resource_cache.hpp"

#include <sys/stat.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace augplan {

struct ResourceCache::Impl {
  struct Shared {
    std::string type;
    std::shared_ptr<const void> object;
  };
  struct Pool {
    std::string type;
    std::vector<std::shared_ptr<void>> idle;
  };
  mutable std::recursive_mutex mutex;  // recursive: a make() may take another resource
  std::map<std::pair<std::string, std::string>, Shared> shared;
  std::map<std::pair<std::string, std::string>, Pool> pools;
  std::map<std::string, Counts> counts;
};

ResourceCache::ResourceCache() : impl_(std::make_shared<Impl>()) {}
ResourceCache::~ResourceCache() = default;

ResourceCache& ResourceCache::process() {
  static ResourceCache* cache = new ResourceCache();  // never destroyed (see the header)
  return *cache;
}

namespace {
void check_type(const std::string& kind, const std::string& have, const char* want) {
  if (have != want)
    throw std::logic_error("ResourceCache: kind '" + kind + "' holds another type (" + have + ", asked for " + want +
                           "); use one kind per type");
}
}  // namespace

std::shared_ptr<const void> ResourceCache::find_or_build(const std::string& kind, const std::string& key,
                                                         const char* type,
                                                         const std::function<std::shared_ptr<const void>()>& make) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  auto it = impl_->shared.find({kind, key});
  if (it != impl_->shared.end()) {
    check_type(kind, it->second.type, type);
    ++impl_->counts[kind].reuses;
    return it->second.object;
  }
  std::shared_ptr<const void> object = make();  // a throwing make() caches nothing
  ++impl_->counts[kind].builds;
  impl_->shared[{kind, key}] = {type, object};
  return object;
}

std::shared_ptr<void> ResourceCache::take_or_build(const std::string& kind, const std::string& key, const char* type,
                                                   const std::function<std::shared_ptr<void>()>& make) {
  {
    std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
    auto it = impl_->pools.find({kind, key});
    if (it != impl_->pools.end()) {
      check_type(kind, it->second.type, type);
      if (!it->second.idle.empty()) {
        std::shared_ptr<void> object = std::move(it->second.idle.back());
        it->second.idle.pop_back();
        ++impl_->counts[kind].reuses;
        return object;
      }
    } else {
      impl_->pools[{kind, key}].type = type;
    }
  }
  std::shared_ptr<void> object = make();  // outside the lock: concurrent callers build their own
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  ++impl_->counts[kind].builds;
  return object;
}

void ResourceCache::give_back(const std::weak_ptr<Impl>& weak, const std::string& kind, const std::string& key,
                              std::shared_ptr<void> object) {
  const std::shared_ptr<Impl> impl = weak.lock();
  if (!impl) return;  // the cache is gone: the object is simply released
  std::lock_guard<std::recursive_mutex> lock(impl->mutex);
  const auto it = impl->pools.find({kind, key});
  if (it != impl->pools.end()) it->second.idle.push_back(std::move(object));  // else: cleared meanwhile
}

ResourceCache::Counts ResourceCache::counts(const std::string& kind) const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  const auto it = impl_->counts.find(kind);
  return it == impl_->counts.end() ? Counts{} : it->second;
}

std::vector<std::pair<std::string, ResourceCache::Counts>> ResourceCache::all_counts() const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  return {impl_->counts.begin(), impl_->counts.end()};
}

void ResourceCache::clear() {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  impl_->shared.clear();
  impl_->pools.clear();
}

std::string resource_key(const Params& params) {
  std::string key;
  for (const auto& [name, value] : params.all()) {
    key += name + "=" + format_param_value(value);
    if (const auto* s = std::get_if<std::string>(&value)) {
      struct stat st {};
      if (!s->empty() && ::stat(s->c_str(), &st) == 0 && S_ISREG(st.st_mode))
        key += "@" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
               std::to_string(st.st_mtim.tv_nsec);
    }
    key += "\n";
  }
  return key;
}

}  // namespace augplan
