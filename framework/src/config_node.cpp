#include "augplan/runtime/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace augplan {

ConfigNode ConfigNode::scalar(std::string value, Location loc, bool quoted) {
  ConfigNode n;
  n.kind_ = Kind::Scalar;
  n.text_ = std::move(value);
  n.loc_ = std::move(loc);
  n.quoted_ = quoted;
  return n;
}
ConfigNode ConfigNode::map(Location loc) {
  ConfigNode n;
  n.kind_ = Kind::Map;
  n.loc_ = std::move(loc);
  return n;
}
ConfigNode ConfigNode::sequence(Location loc) {
  ConfigNode n;
  n.kind_ = Kind::Sequence;
  n.loc_ = std::move(loc);
  return n;
}
ConfigNode ConfigNode::null(Location loc) {
  ConfigNode n;
  n.loc_ = std::move(loc);
  return n;
}

const char* ConfigNode::kind_name() const {
  switch (kind_) {
    case Kind::Null: return "null";
    case Kind::Scalar: return "a scalar";
    case Kind::Sequence: return "a list";
    case Kind::Map: return "a mapping";
  }
  return "?";
}

const ConfigNode::Entry* ConfigNode::find_entry(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}
const ConfigNode* ConfigNode::find(std::string_view key) const {
  const Entry* e = find_entry(key);
  return e ? &e->value : nullptr;
}
ConfigNode* ConfigNode::find(std::string_view key) {
  for (auto& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}
ConfigNode& ConfigNode::set(const std::string& key, ConfigNode value, Location key_loc) {
  if (kind_ != Kind::Map) {
    kind_ = Kind::Map;
    items_.clear();
    text_.clear();
  }
  for (auto& e : entries_) {
    if (e.key == key) {
      e.value = std::move(value);
      if (!key_loc.file.empty()) e.key_location = std::move(key_loc);
      return e.value;
    }
  }
  entries_.push_back({key, std::move(key_loc), std::move(value)});
  return entries_.back().value;
}
bool ConfigNode::erase(std::string_view key) {
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->key == key) {
      entries_.erase(it);
      return true;
    }
  }
  return false;
}
std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e.key);
  return k;
}

namespace {

Location at(const YAML::Mark& m, const std::string& file) {
  return {file, m.line + 1, m.column + 1};
}

// Bounds on what one YAML text may expand to. yaml-cpp shares an aliased node instead of copying
// it, so a 400-byte "billion laughs" text or a self-referencing alias (`&a [*a]`) parses fine and
// only explodes - or recurses forever - when it is walked. The walk below is the one place every
// YAML text of the framework (pipelines, includes, overrides, layouts, sweep files) is expanded,
// so the limits live here (docs/robustness.md, "YAML limits").
constexpr int kMaxYamlDepth = 64;
constexpr std::size_t kMaxYamlNodes = 1'000'000;
constexpr std::size_t kMaxYamlScalarBytes = 64u << 20;
// One value (or key) longer than this is refused: nothing in a pipeline is that long, and
// every later check that echoes or compares it would pay for its length.
constexpr std::size_t kMaxScalarBytes = 1u << 20;

struct ConvertBudget {
  const std::string& file;
  std::vector<YAML::Node> path;  // ancestors of the node being converted, for alias cycles
  std::size_t nodes = 0;
  std::size_t scalar_bytes = 0;
};

[[noreturn]] void too_big(const Location& loc, const std::string& what) {
  throw ConfigError(Diagnostic{loc, "", "", what});
}

void check_scalar_size(const std::string& text, const Location& loc, const std::string& key) {
  if (text.size() > kMaxScalarBytes)
    throw ConfigError(Diagnostic{loc, "", key.size() > 80 ? key.substr(0, 77) + "..." : key,
                                 "a value longer than " + std::to_string(kMaxScalarBytes >> 20) +
                                     " MiB (" + std::to_string(text.size()) + " bytes)"});
}

// `key`: the mapping key whose value `y` is, if any (names the value in errors).
ConfigNode convert(const YAML::Node& y, ConvertBudget& budget, const std::string& key = "") {
  const std::string& file = budget.file;
  const Location loc = at(y.Mark(), file);
  if (++budget.nodes > kMaxYamlNodes)
    too_big(loc, "YAML expands to more than " + std::to_string(kMaxYamlNodes) +
                     " nodes (aliases are expanded where they are used; an alias bomb?)");
  if (y.IsSequence() || y.IsMap()) {
    for (const auto& ancestor : budget.path)
      if (ancestor.is(y)) too_big(loc, "alias cycle: an alias refers to a node that contains it");
    if (static_cast<int>(budget.path.size()) >= kMaxYamlDepth)
      too_big(loc, "YAML nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  }
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return ConfigNode::null(loc);
    case YAML::NodeType::Scalar:
      check_scalar_size(y.Scalar(), loc, key);
      budget.scalar_bytes += y.Scalar().size();
      if (budget.scalar_bytes > kMaxYamlScalarBytes)
        too_big(loc, "YAML expands to more than " + std::to_string(kMaxYamlScalarBytes >> 20) +
                         " MiB of text (aliases are expanded where they are used; an alias bomb?)");
      // yaml-cpp tags quoted scalars "!" and plain ones "?".
      return ConfigNode::scalar(y.Scalar(), loc, y.Tag() == "!");
    case YAML::NodeType::Sequence: {
      ConfigNode n = ConfigNode::sequence(loc);
      budget.path.push_back(y);
      for (const auto& item : y) n.items().push_back(convert(item, budget));
      budget.path.pop_back();
      return n;
    }
    case YAML::NodeType::Map: {
      ConfigNode n = ConfigNode::map(loc);
      budget.path.push_back(y);
      // key -> entry, for duplicate keys: a linear scan is O(n^2) in a big mapping, but a hash
      // table for each of 100 000 small ones costs more than the scan; so built past 16 keys.
      constexpr std::size_t kSmallMap = 16;
      std::unordered_map<std::string, std::size_t> seen;
      for (const auto& kv : y) {
        const Location key_loc = at(kv.first.Mark(), file);
        if (!kv.first.IsScalar())
          throw ConfigError(Diagnostic{key_loc, "", "", "mapping keys must be plain names"});
        const std::string key = kv.first.Scalar();
        check_scalar_size(key, key_loc, "");
        const ConfigNode::Entry* prev = nullptr;
        if (n.entries().size() <= kSmallMap) {
          for (const auto& e : n.entries())
            if (e.key == key) prev = &e;
        } else {
          if (seen.empty())
            for (std::size_t k = 0; k < n.entries().size(); ++k) seen.emplace(n.entries()[k].key, k);
          if (const auto it = seen.find(key); it != seen.end()) prev = &n.entries()[it->second];
        }
        if (prev) {
          throw ConfigError(Diagnostic{key_loc, "", key,
                                       "duplicate key (first set at line " +
                                           std::to_string(prev->key_location.line) + ", column " +
                                           std::to_string(prev->key_location.column) + ")"});
        }
        if (!seen.empty()) seen.emplace(key, n.entries().size());
        n.entries().push_back({key, key_loc, convert(kv.second, budget, key)});
      }
      budget.path.pop_back();
      return n;
    }
  }
  return ConfigNode::null(loc);
}

void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: out << YAML::Null; break;
    case ConfigNode::Kind::Scalar:
      if (n.quoted()) out << YAML::DoubleQuoted;
      out << n.text();
      break;
    case ConfigNode::Kind::Sequence: {
      // Short lists of scalars read better inline ([x, y, z]).
      bool flat = n.items().size() <= 8;
      for (const auto& i : n.items()) flat = flat && i.is_scalar();
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& i : n.items()) emit(out, i);
      out << YAML::EndSeq;
      break;
    }
    case ConfigNode::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& e : n.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

// Line (1-based) of a second document in `text` ("---" or "..." followed by more content), or 0.
// yaml-cpp 0.7's LoadAll() can loop forever on some malformed input (yaml-cpp PR #1319), so
// documents are counted here and only the first is parsed with Load().
int second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_no;
    pos = end + 1;
    const bool marker_start = line.rfind("---", 0) == 0 && (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
    const bool marker_end = line.rfind("...", 0) == 0 && (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
    if (marker_start) {
      if (content || ended) return line_no;
      continue;
    }
    if (marker_end) {
      ended = true;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line[first] == '%' && !content) continue;  // directive
    if (ended) return line_no;
    content = true;
  }
  return 0;
}

// Length of the well-formed UTF-8 sequence starting at text[i], or 0 (a stray continuation
// byte, an overlong form, a surrogate, past U+10FFFF or cut off by the end of the text).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3;
  else if (c >= 0xF0 && c <= 0xF4) n = 4;
  else return 0;
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  const unsigned char d = byte(i + 1);
  if ((c == 0xE0 && d < 0xA0) || (c == 0xF0 && d < 0x90)) return 0;  // overlong
  if (c == 0xED && d > 0x9F) return 0;                                // UTF-16 surrogate
  if (c == 0xF4 && d > 0x8F) return 0;                                // past U+10FFFF
  return n;
}

// yaml-cpp takes bytes that are not UTF-8 as they are (or, after a leading FF FE or 00, guesses
// UTF-16/32 and reads garbage), and stops at or garbles NUL bytes. Both are refused here, before
// it sees the text, at their line and column (columns count characters).
void check_encoding(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c == 0 ? 0 : utf8_sequence_length(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw ConfigError(Diagnostic{{file, line, column}, "", "",
                                   (c == 0 ? std::string("NUL byte") : "invalid UTF-8 byte " + std::string(hex)) +
                                       " (YAML text must be UTF-8)"});
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

}  // namespace

ConfigNode parse_yaml(const std::string& text, const std::string& file) {
  check_encoding(text, file);
  if (const int line = second_document_line(text))
    throw ConfigError(Diagnostic{{file, line, 1}, "", "", "more than one YAML document ('---') in one file"});
  try {
    ConvertBudget budget{file, {}, 0, 0};
    return convert(YAML::Load(text), budget);
  } catch (const YAML::Exception& e) {
    throw ConfigError(Diagnostic{at(e.mark, file), "", "", "malformed YAML: " + e.msg});
  }
}

namespace {

// Parsed files by path and text: a sweep validates thousands of grid points of one pipeline and
// its includes, and re-parsing the same text dominated that time. The text is compared, not a
// timestamp, so an edited file is always parsed again. Only small files are kept.
struct ParsedFile {
  std::string text;
  ConfigNode node;
};
constexpr std::size_t kMaxCachedFileBytes = 1u << 20;
constexpr std::size_t kMaxCachedFiles = 256;
std::mutex parsed_mutex;
std::unordered_map<std::string, ParsedFile> parsed_files;

}  // namespace

ConfigNode load_yaml_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) {
    throw ConfigError(Diagnostic{{path.string(), 0, 0}, "", "", why});
  };
  std::error_code ec;
  // Only regular files are opened: reading a FIFO nobody writes (or a device) blocks forever.
  const fs::file_status st = fs::status(path, ec);  // follows symbolic links
  if (ec || !fs::exists(st)) {
    if (ec == std::errc::too_many_symbolic_link_levels)
      fail("symbolic link loop (ELOOP: too many levels of symbolic links)");
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      fail("cannot be read: " + ec.message());
    std::error_code lec;
    if (fs::is_symlink(fs::symlink_status(path, lec))) fail("symbolic link to a file that does not exist");
    fail("file not found");
  }
  if (fs::is_directory(st)) fail("is a directory, not a YAML file");
  if (!fs::is_regular_file(st)) {
    const fs::file_type t = st.type();
    fail(t == fs::file_type::fifo     ? "is a named pipe (FIFO), not a regular file"
         : t == fs::file_type::socket ? "is a socket, not a regular file"
         : t == fs::file_type::block || t == fs::file_type::character ? "is a device, not a regular file"
                                                                      : "is not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(Diagnostic{{path.string(), 0, 0}, "", "", "cannot be read"});
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = std::move(s).str();
  const std::string key = path.string();
  if (text.size() <= kMaxCachedFileBytes) {
    std::lock_guard<std::mutex> lock(parsed_mutex);
    const auto it = parsed_files.find(key);
    if (it != parsed_files.end() && it->second.text == text) return it->second.node;
  }
  ConfigNode node = parse_yaml(text, key);
  if (text.size() <= kMaxCachedFileBytes) {
    std::lock_guard<std::mutex> lock(parsed_mutex);
    if (parsed_files.size() >= kMaxCachedFiles) parsed_files.clear();
    parsed_files[key] = ParsedFile{std::move(text), node};
  }
  return node;
}

void merge_into(ConfigNode& base, const ConfigNode& overlay) {
  if (base.is_map() && overlay.is_map()) {
    for (const auto& e : overlay.entries()) {
      if (ConfigNode* existing = base.find(e.key)) {
        merge_into(*existing, e.value);
      } else {
        base.set(e.key, e.value, e.key_location);
      }
    }
    return;
  }
  base = overlay;
}

std::string to_yaml(const ConfigNode& node) {
  YAML::Emitter out;
  emit(out, node);
  return std::string(out.c_str()) + "\n";
}

}  // namespace augplan
