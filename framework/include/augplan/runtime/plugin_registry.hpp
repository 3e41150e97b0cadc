// augplan runtime — finds, loads and indexes plugin libraries.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/plugin.hpp"

namespace augplan {

/// A plugin that could not be loaded; what() names the file and the reason (dlerror() verbatim).
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PluginLibrary {
  std::filesystem::path path;  // as loaded; "<builtin>" for in-process specs
  std::string name;
  std::string version;
  std::string framework_version;
  std::vector<StageSpec> specs;     // empty until loaded
  std::vector<std::string> types;   // the stage types it provides (known before loading)
  bool loaded = false;
};

/// All stage types known to this process.
class PluginRegistry {
 public:
  /// Knows the layouts of the core messages (augplan/messages.hpp) as libaugplan was built.
  PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// The plugin search path: `cli_paths` (--plugin-path), then $AUGPLAN_PLUGIN_PATH
  /// (':'-separated), then the plugin folder of this installation (next to the executable
  /// or libaugplan: <prefix>/lib/augplan/plugins).
  static std::vector<std::filesystem::path> search_path(
      const std::vector<std::filesystem::path>& cli_paths);

  /// Registers every entry of `path`: a folder (all *.so in it, sorted by name) or a .so file.
  /// A library file name already seen in an earlier entry is skipped (like $PATH).
  /// A library with an up-to-date manifest (`<file>.manifest`, written at build time by
  /// augplan_manifest) is indexed from it and only dlopen()ed when one of its types is used,
  /// so that a pipeline pays only for the plugins it needs; others are loaded at once.
  void load_search_path(const std::vector<std::filesystem::path>& path);
  /// Loads one library now. Throws PluginError.
  void load_library(const std::filesystem::path& file);

  /// Writes `<file>.manifest` for a plugin library (loads it to read its types).
  static void write_manifest(const std::filesystem::path& file);
  /// Registers specs defined in this process (tests, benchmarks).
  void add_builtin(const std::string& library_name, std::vector<StageSpec> specs);

  /// The spec of `type` (loading its library if needed), or nullptr. Throws PluginError when a
  /// library indexed from its manifest fails to load.
  const StageSpec* find(const std::string& type) const;
  const PluginLibrary* library_of(const std::string& type) const;
  std::vector<std::string> type_names() const;  // sorted
  const std::vector<std::unique_ptr<PluginLibrary>>& libraries() const { return libraries_; }

 private:
  void index(PluginLibrary& lib);
  bool index_from_manifest(const std::filesystem::path& file);
  void load_into(PluginLibrary& lib) const;
  /// One layout per message type name: the ports of a loaded library against every library
  /// loaded before it (and the core messages). Throws PluginError naming both declarations.
  void check_message_layouts(const PluginLibrary& lib) const;
  std::vector<std::unique_ptr<PluginLibrary>> libraries_;
  // type -> (spec once loaded, library)
  mutable std::map<std::string, std::pair<const StageSpec*, PluginLibrary*>> by_type_;
  std::vector<std::string> loaded_file_names_;
  struct MessageDeclaration {
    std::string layout;  // message_layout<T>()
    std::string where;   // "library 'x' ('file'), stage 't' output 'p'"
  };
  template <class... Core>
  void add_core_layouts();  // the core messages' layouts, as libaugplan was built
  mutable std::map<std::string, MessageDeclaration> message_layouts_;  // type name -> first declaration
  mutable std::mutex mutex_;
};

}  // namespace augplan
