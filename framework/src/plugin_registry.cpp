#include "augplan/runtime/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

#include "augplan/messages.hpp"

namespace augplan {
namespace fs = std::filesystem;

namespace {

// major.minor must agree: before 1.0 a minor release may change the SDK.
std::string major_minor(const std::string& v) {
  const auto first = v.find('.');
  if (first == std::string::npos) return v;
  const auto second = v.find('.', first + 1);
  return v.substr(0, second);
}

fs::path this_library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_library_dir), &info) && info.dli_fname)
    return fs::absolute(info.dli_fname).parent_path();
  return {};
}

void check_spec(const StageSpec& s, const PluginLibrary& lib) {
  static const std::regex type_re("[a-z][a-z0-9_]*(\\.[a-z0-9][a-z0-9_]*)+");
  auto fail = [&](const std::string& why) {
    throw PluginError("plugin '" + lib.path.string() + "' (library '" + lib.name +
                      "'): stage type '" + s.type + "': " + why);
  };
  if (!std::regex_match(s.type, type_re)) fail("type names look like 'family.name' (lower case)");
  if (!s.create) fail("no create function");
  std::set<std::string> names;
  for (const auto& i : s.inputs)
    if (!names.insert("in:" + i.name).second) fail("input '" + i.name + "' declared twice");
  for (const auto& o : s.outputs)
    if (!names.insert("out:" + o.name).second) fail("output '" + o.name + "' declared twice");
  for (const auto& p : s.params) {
    if (!names.insert("param:" + p.name).second) fail("parameter '" + p.name + "' declared twice");
  }
  // Bare type names belong to the core messages; a plugin's own message is "family.Name"
  // (AUGPLAN_MESSAGE_NAMED), so two plugins cannot both mean different things by "Lap".
  auto check_type = [&](const std::string& type, const char* dir, const std::string& port) {
    if (type == kAnyType || type.find('.') != std::string::npos || is_core_message_name(type)) return;
    fail(std::string(dir) + " '" + port + "' has message type '" + type +
         "', which is no core message: a plugin-defined message needs a namespaced name, e.g. "
         "AUGPLAN_MESSAGE_NAMED(" + type + ", \"family." + type + "\") (augplan/message.hpp)");
  };
  for (const auto& i : s.inputs) check_type(i.type, "input", i.name);
  for (const auto& o : s.outputs) check_type(o.type, "output", o.name);
}

// Every typed port of a library's specs: (type, layout, where it is declared).
struct PortDeclaration {
  const std::string* type;
  const std::string* layout;
  std::string where;
};
std::vector<PortDeclaration> typed_ports(const PluginLibrary& lib) {
  std::vector<PortDeclaration> out;
  auto where = [&](const StageSpec& s, const char* dir, const std::string& port) {
    return "library '" + lib.name + "' ('" + lib.path.string() + "'), stage '" + s.type + "' " + dir + " '" +
           port + "'";
  };
  for (const auto& s : lib.specs) {
    for (const auto& i : s.inputs)
      if (!i.layout.empty()) out.push_back({&i.type, &i.layout, where(s, "input", i.name)});
    for (const auto& o : s.outputs)
      if (!o.layout.empty()) out.push_back({&o.type, &o.layout, where(s, "output", o.name)});
  }
  return out;
}

}  // namespace

template <class... Core>
void PluginRegistry::add_core_layouts() {
  // kCoreMessageNames (message.hpp) is the list AUGPLAN_MESSAGE admits; this one must be the same.
  static_assert(sizeof...(Core) == std::size(kCoreMessageNames), "register every core message once");
  static_assert((is_core_message_name(Core::kTypeName) && ...), "only core messages here");
  const std::string where = "augplan's core messages (augplan/messages.hpp, libaugplan)";
  ((message_layouts_[std::string(Core::kTypeName)] = {message_layout<Core>(), where}), ...);
}

PluginRegistry::PluginRegistry() {
  // The core messages as libaugplan was built: a plugin compiled against another
  // augplan/messages.hpp (or with flags that change Eigen's alignment) is refused by name.
  add_core_layouts<RgbImage, DepthImage, LabelImage, CameraInfo, Pose, VehicleState, PointCloud, Path, Trajectory,
                   Goal, Metrics, MapHandle, WorldHandle>();
}

void PluginRegistry::check_message_layouts(const PluginLibrary& lib) const {
  const auto ports = typed_ports(lib);
  // All of the library's ports first, so that a refused library records nothing.
  std::map<std::string, const PortDeclaration*> own;
  for (const auto& p : ports) {
    const PortDeclaration* first = own.emplace(*p.type, &p).first->second;
    const auto known = message_layouts_.find(*p.type);
    const std::string& layout = known != message_layouts_.end() ? known->second.layout : *first->layout;
    const std::string& there = known != message_layouts_.end() ? known->second.where : first->where;
    if (*p.layout != layout)
      throw PluginError("message type '" + *p.type + "' is declared with two layouts: " + layout + " by " + there +
                        ", and " + *p.layout + " by " + p.where +
                        ": the plugins were built from different definitions of the message; rebuild both "
                        "from one header, or give the new layout another name or layout version "
                        "(AUGPLAN_MESSAGE_NAMED(Name, \"family.Name\", version))");
  }
  for (const auto& [type, p] : own) message_layouts_.emplace(type, MessageDeclaration{*p->layout, p->where});
}

std::vector<fs::path> PluginRegistry::search_path(const std::vector<fs::path>& cli_paths) {
  std::vector<fs::path> path = cli_paths;
  if (const char* env = std::getenv("AUGPLAN_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) path.emplace_back(item);
  }
  // libaugplan lives in <prefix>/lib (installed) or <build>/lib (build tree); plugins in
  // lib/augplan/plugins below the same folder in both layouts.
  const fs::path lib_dir = this_library_dir();
  if (!lib_dir.empty()) path.push_back(lib_dir / "augplan" / "plugins");
  return path;
}

void PluginRegistry::load_search_path(const std::vector<fs::path>& path) {
  std::set<fs::path> seen;
  for (const auto& entry : path) {
    std::error_code ec;
    if (fs::is_directory(entry, ec)) {
      std::vector<fs::path> files;
      for (const auto& f : fs::directory_iterator(entry, ec))
        if (f.path().extension() == ".so" && f.is_regular_file()) files.push_back(f.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        const fs::path canon = fs::weakly_canonical(f, ec);
        const std::string fname = f.filename().string();
        if (seen.count(canon) ||
            std::find(loaded_file_names_.begin(), loaded_file_names_.end(), fname) !=
                loaded_file_names_.end())
          continue;  // shadowed by an earlier search-path entry
        seen.insert(canon);
        if (!index_from_manifest(f)) load_library(f);
      }
    } else if (fs::is_regular_file(entry, ec)) {
      const fs::path canon = fs::weakly_canonical(entry, ec);
      if (seen.insert(canon).second && !index_from_manifest(entry)) load_library(entry);
    }
    // Entries that do not exist are skipped: AUGPLAN_PLUGIN_PATH may list optional folders.
  }
}

namespace {

// Opens the library and checks its descriptor; fills name/version/specs of `lib`.
void open_plugin(PluginLibrary& lib) {
  const fs::path& file = lib.path;
  const std::string where = "plugin '" + file.string() + "'";
  dlerror();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw PluginError("cannot load " + where + ": " + (err ? err : "unknown dlopen error"));
  }
  // Libraries stay loaded for the life of the process: their specs hold code pointers.
  dlerror();
  void* sym = dlsym(handle, AUGPLAN_PLUGIN_ENTRY_SYMBOL);
  if (!sym) {
    throw PluginError(where + " is not an augplan plugin: it has no entry point '" +
                      std::string(AUGPLAN_PLUGIN_ENTRY_SYMBOL) +
                      "' (define one with AUGPLAN_PLUGIN in <augplan/plugin.hpp>)");
  }
  using Entry = const PluginDescriptor* (*)();
  const PluginDescriptor* d = reinterpret_cast<Entry>(sym)();
  if (!d || d->magic != kPluginMagic)
    throw PluginError(where + " is not an augplan plugin: its entry point returned no valid descriptor");
  const std::string lib_name = d->library_name ? d->library_name : "?";
  const std::string fw = d->framework_version ? d->framework_version : "?";
  if (d->abi_version != kPluginAbiVersion) {
    throw PluginError(where + " (library '" + lib_name + "') was built for plugin ABI " +
                      std::to_string(d->abi_version) + " (augplan " + fw +
                      "), but this augplan " + kFrameworkVersion + " has plugin ABI " +
                      std::to_string(kPluginAbiVersion) + ": rebuild the plugin against this SDK");
  }
  if (major_minor(fw) != major_minor(kFrameworkVersion)) {
    throw PluginError(where + " (library '" + lib_name + "') was built against augplan " + fw +
                      ", but this is augplan " + kFrameworkVersion +
                      " (major.minor must match): rebuild the plugin against this SDK");
  }
  lib.name = lib_name;
  lib.version = d->library_version ? d->library_version : "?";
  lib.framework_version = fw;
  Registry reg;
  try {
    d->register_stages(reg);
  } catch (const std::exception& e) {
    throw PluginError(where + " (library '" + lib_name + "') failed to register its stages: " +
                      e.what());
  }
  lib.specs = std::move(reg.specs());
  lib.types.clear();
  for (const auto& spec : lib.specs) lib.types.push_back(spec.type);
  lib.loaded = true;
}

constexpr const char* kManifestHeader = "augplan-plugin-manifest 1";

fs::path manifest_of(const fs::path& file) { return file.string() + ".manifest"; }

}  // namespace

void PluginRegistry::load_library(const fs::path& file) {
  auto lib = std::make_unique<PluginLibrary>();
  lib->path = file;
  open_plugin(*lib);
  index(*lib);
  libraries_.push_back(std::move(lib));
  loaded_file_names_.push_back(file.filename().string());
}

void PluginRegistry::write_manifest(const fs::path& file) {
  PluginLibrary lib;
  lib.path = file;
  open_plugin(lib);
  std::error_code ec;
  std::ostringstream out;
  out << kManifestHeader << "\n"
      << "size " << fs::file_size(file, ec) << "\n"
      << "abi " << kPluginAbiVersion << "\n"
      << "framework " << lib.framework_version << "\n"
      << "library " << lib.name << " " << lib.version << "\n";
  for (const auto& t : lib.types) out << "type " << t << "\n";
  const fs::path target = manifest_of(file);
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << out.str();
    if (!f) throw PluginError("cannot write " + tmp.string());
  }
  fs::rename(tmp, target);
}

// Indexes a library from its manifest without loading it; false when there is no usable
// manifest (missing, for another library size or SDK version, malformed).
bool PluginRegistry::index_from_manifest(const fs::path& file) {
  std::ifstream in(manifest_of(file));
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return false;
  auto lib = std::make_unique<PluginLibrary>();
  lib->path = file;
  std::error_code ec;
  bool size_ok = false, abi_ok = false, fw_ok = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "size") {
      std::uintmax_t n = 0;
      ls >> n;
      size_ok = n == fs::file_size(file, ec);
    } else if (key == "abi") {
      std::uint32_t abi = 0;
      ls >> abi;
      abi_ok = abi == kPluginAbiVersion;
    } else if (key == "framework") {
      ls >> lib->framework_version;
      fw_ok = major_minor(lib->framework_version) == major_minor(kFrameworkVersion);
    } else if (key == "library") {
      ls >> lib->name >> lib->version;
    } else if (key == "type") {
      std::string t;
      ls >> t;
      lib->types.push_back(t);
    } else {
      return false;
    }
  }
  // A stale or foreign manifest is ignored: the library is then loaded and checked normally.
  if (!size_ok || !abi_ok || !fw_ok || lib->name.empty()) return false;
  index(*lib);
  libraries_.push_back(std::move(lib));
  loaded_file_names_.push_back(file.filename().string());
  return true;
}

void PluginRegistry::load_into(PluginLibrary& lib) const {
  const std::vector<std::string> promised = lib.types;
  open_plugin(lib);
  for (const auto& t : promised)
    if (std::find(lib.types.begin(), lib.types.end(), t) == lib.types.end())
      throw PluginError("plugin '" + lib.path.string() + "' does not define stage type '" + t +
                        "' listed in its manifest " + manifest_of(lib.path).string() +
                        " (stale manifest: rebuild the plugin)");
  for (const auto& spec : lib.specs) {
    auto it = by_type_.find(spec.type);
    if (it != by_type_.end() && it->second.second == &lib) it->second.first = &spec;
  }
}

void PluginRegistry::add_builtin(const std::string& library_name, std::vector<StageSpec> specs) {
  auto lib = std::make_unique<PluginLibrary>();
  lib->path = "<builtin>";
  lib->name = library_name;
  lib->version = kFrameworkVersion;
  lib->framework_version = kFrameworkVersion;
  lib->specs = std::move(specs);
  for (const auto& spec : lib->specs) lib->types.push_back(spec.type);
  lib->loaded = true;
  index(*lib);
  libraries_.push_back(std::move(lib));
}

void PluginRegistry::index(PluginLibrary& lib) {
  if (lib.loaded)
    for (const auto& s : lib.specs) check_spec(s, lib);
  for (const auto& t : lib.types) {
    auto it = by_type_.find(t);
    if (it != by_type_.end()) {
      const PluginLibrary* other = it->second.second;
      throw PluginError("stage type '" + t + "' is defined twice: by '" +
                        other->path.string() + "' (library '" + other->name + "') and by '" +
                        lib.path.string() + "' (library '" + lib.name + "')");
    }
  }
  if (lib.loaded) check_message_layouts(lib);
  for (const auto& t : lib.types) by_type_[t] = {nullptr, &lib};
  for (const auto& s : lib.specs) by_type_[s.type].first = &s;
}

const StageSpec* PluginRegistry::find(const std::string& type) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_type_.find(type);
  if (it == by_type_.end()) return nullptr;
  if (!it->second.second->loaded) {
    load_into(*it->second.second);
    for (const auto& s : it->second.second->specs) check_spec(s, *it->second.second);
    check_message_layouts(*it->second.second);
  }
  return it->second.first;
}
const PluginLibrary* PluginRegistry::library_of(const std::string& type) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_type_.find(type);
  return it == by_type_.end() ? nullptr : it->second.second;
}
std::vector<std::string> PluginRegistry::type_names() const {
  std::vector<std::string> names;
  for (const auto& [k, v] : by_type_) names.push_back(k);
  return names;
}

}  // namespace augplan
