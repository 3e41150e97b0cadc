// OBJ and PLY readers (our own, small): only the geometry the simulator needs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "augplan/input_checks.hpp"
#include "augplan/sim/mesh_io.hpp"

namespace augplan::sim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, int line, const std::string& msg) {
  throw MeshError(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                  msg);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

/// Opens `file` for reading: a folder (which an ifstream opens and reads as empty) is an error.
std::ifstream open_mesh(const fs::path& file, std::ios::openmode mode) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) fail(file, 0, "is a directory (expected a mesh file)");
  std::ifstream in(file, mode);
  if (!in) fail(file, 0, "cannot open the file");
  return in;
}

/// `v` as a float vertex when it is finite and within kMaxCoordinate: Embree aborts on rays near
/// coordinates beyond ~1e18, and a double beyond the float range would become infinity. The
/// source (strings) is built only for a bad vertex: meshes have millions of good ones.
template <typename Source>
Eigen::Vector3f checked_vertex(const Eigen::Vector3d& v, Source&& source) {
  if (!(v.array().abs() <= kMaxCoordinate).all()) check_position(v, source());
  return v.cast<float>();
}

/// The readers use the shared checks (InputError); their callers expect MeshError.
template <typename Read>
TriangleMesh reading(const fs::path& file, Read read) {
  try {
    TriangleMesh m = read(file);
    if (m.triangles.empty()) fail(file, 0, "the mesh has no faces (expected at least one triangle)");
    return m;
  } catch (const InputError& e) {
    throw MeshError(e.what());
  }
}

/// A control character (NUL, ...) other than whitespace: binary data, not an OBJ line.
int non_text_byte(const std::string& line) {
  for (unsigned char c : line)
    if ((c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') || c == 0x7f) return c;
  return -1;
}

TriangleMesh read_obj(const fs::path& file) {
  std::ifstream in = open_mesh(file, std::ios::in);
  TriangleMesh m;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const int c = non_text_byte(line); c >= 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      fail(file, lineno, std::string("byte ") + hex + " is not text (expected an OBJ text file)");
    }
    std::istringstream ss(line);
    std::string tag;
    if (!(ss >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      // x y z, then optionally w or r g b; each token must parse in full ("0.5.5" does not).
      std::vector<double> c;
      for (std::string tok; ss >> tok;) {
        char* end = nullptr;
        c.push_back(std::strtod(tok.c_str(), &end));
        if (end != tok.c_str() + tok.size())
          fail(file, lineno, "bad number '" + tok + "' (expected 'v x y z' with three numbers)");
      }
      if (c.size() < 3) fail(file, lineno, "expected 'v x y z' with three numbers");
      m.vertices.push_back(checked_vertex(Eigen::Vector3d(c[0], c[1], c[2]), [&] {
        return InputSource{file.string(), lineno, "vertex " + std::to_string(m.vertices.size() + 1)};
      }));
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string tok;
      while (ss >> tok) {
        const std::string first = tok.substr(0, tok.find('/'));
        int i = 0;
        try {
          std::size_t used = 0;
          i = std::stoi(first, &used);
          if (used != first.size()) throw std::invalid_argument(first);
        } catch (const std::exception&) {
          fail(file, lineno, "bad face index '" + tok + "' (expected an integer, 1-based)");
        }
        const int n = static_cast<int>(m.vertices.size());
        const int resolved = i < 0 ? n + i : i - 1;
        if (i == 0 || resolved < 0 || resolved >= n)
          fail(file, lineno, "face index " + std::to_string(i) + " out of range (have " +
                                 std::to_string(n) + " vertices so far)");
        idx.push_back(resolved);
      }
      if (idx.size() < 3) fail(file, lineno, "a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k)
        m.triangles.emplace_back(idx[0], idx[k], idx[k + 1]);
    }
  }
  return m;
}

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool ply_type(const std::string& name, PlyType& t) {
  static const std::pair<const char*, PlyType> kTypes[] = {
      {"char", PlyType::I8},    {"int8", PlyType::I8},     {"uchar", PlyType::U8},
      {"uint8", PlyType::U8},   {"short", PlyType::I16},   {"int16", PlyType::I16},
      {"ushort", PlyType::U16}, {"uint16", PlyType::U16},  {"int", PlyType::I32},
      {"int32", PlyType::I32},  {"uint", PlyType::U32},    {"uint32", PlyType::U32},
      {"float", PlyType::F32},  {"float32", PlyType::F32}, {"double", PlyType::F64},
      {"float64", PlyType::F64}};
  for (const auto& [n, v] : kTypes)
    if (name == n) {
      t = v;
      return true;
    }
  return false;
}

int ply_size(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 0;
}

double ply_decode(PlyType t, const char* p) {
  switch (t) {
    case PlyType::I8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case PlyType::U8: { std::uint8_t v; std::memcpy(&v, p, 1); return v; }
    case PlyType::I16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case PlyType::U16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case PlyType::I32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case PlyType::U32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case PlyType::F32: { float v; std::memcpy(&v, p, 4); return v; }
    case PlyType::F64: { double v; std::memcpy(&v, p, 8); return v; }
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::U8;
  PlyType type = PlyType::F32;
};
struct PlyElement {
  std::string name;
  int line = 0;  // of its 'element' header line
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

// Face indices are ints, so no element may have more rows than an int can count.
constexpr std::uint64_t kMaxPlyCount = std::numeric_limits<int>::max();

TriangleMesh read_ply(const fs::path& file) {
  std::ifstream in = open_mesh(file, std::ios::binary);
  std::string line;
  int lineno = 0;
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next_line() || line != "ply") fail(file, 1, "not a PLY file (expected 'ply' on the first line)");
  bool binary = false, have_format = false;
  std::vector<PlyElement> elements;
  while (true) {
    if (!next_line()) fail(file, lineno, "header ends without 'end_header'");
    std::istringstream ss(line);
    std::string kw;
    ss >> kw;
    if (kw == "end_header") break;
    if (kw == "comment" || kw == "obj_info" || kw.empty()) continue;
    if (kw == "format") {
      std::string fmt, ver;
      ss >> fmt >> ver;
      if (fmt == "ascii") binary = false;
      else if (fmt == "binary_little_endian") binary = true;
      else
        fail(file, lineno, "unsupported PLY format '" + fmt +
                               "' (expected ascii or binary_little_endian)");
      have_format = true;
    } else if (kw == "element") {
      PlyElement e;
      std::string count;
      ss >> e.name >> count;
      if (e.name.empty() || count.empty()) fail(file, lineno, "expected 'element <name> <count>'");
      char* end = nullptr;
      const long double n = std::strtold(count.c_str(), &end);
      if (end != count.c_str() + count.size())
        fail(file, lineno, "element " + e.name + ": expected a count (a whole number), got '" + count + "'");
      e.line = lineno;
      e.count = check_count(n, kMaxPlyCount, {file.string(), lineno, "element " + e.name});
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) fail(file, lineno, "'property' before any 'element'");
      PlyProperty p;
      std::string t;
      ss >> t;
      if (t == "list") {
        std::string ct, vt;
        ss >> ct >> vt >> p.name;
        p.is_list = true;
        if (!ply_type(ct, p.count_type) || !ply_type(vt, p.type))
          fail(file, lineno, "unknown PLY list types '" + ct + " " + vt + "'");
      } else {
        ss >> p.name;
        if (!ply_type(t, p.type)) fail(file, lineno, "unknown PLY property type '" + t + "'");
      }
      if (p.name.empty()) fail(file, lineno, "property without a name");
      elements.back().props.push_back(p);
    } else {
      fail(file, lineno, "unknown PLY header keyword '" + kw + "'");
    }
  }
  if (!have_format) fail(file, 0, "PLY header has no 'format' line");
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(file, ec);

  TriangleMesh m;
  bool have_vertices = false, have_faces = false;
  for (const PlyElement& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iface = -1;
    for (int k = 0; k < static_cast<int>(e.props.size()); ++k) {
      const auto& n = e.props[k].name;
      if (n == "x") ix = k;
      if (n == "y") iy = k;
      if (n == "z") iz = k;
      if ((n == "vertex_indices" || n == "vertex_index") && e.props[k].is_list) iface = k;
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
      fail(file, e.line, "element vertex lacks x, y or z properties");
    if (is_face && iface < 0) fail(file, e.line, "element face lacks a vertex_indices list");
    if (e.count > 0 && e.props.empty())
      fail(file, e.line, "element " + e.name + " has " + std::to_string(e.count) +
                             " rows but no properties (expected 'property' lines after it)");
    if (is_face && e.count > 0 && !have_vertices)
      fail(file, e.line, "element face comes before any vertex element (expected 'element vertex' first)");
    if (binary) {
      // Refuse a count that the rest of the file cannot hold before looping over it (worded as
      // the truncated file it is).
      std::uint64_t row_bytes = 0;
      for (const auto& p : e.props) row_bytes += ply_size(p.is_list ? p.count_type : p.type);
      const auto pos = static_cast<std::uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
      check_count(static_cast<long double>(e.count), kMaxPlyCount,
                  {file.string(), e.line, "unexpected end of binary data in element " + e.name}, row_bytes,
                  file_size > pos ? file_size - pos : 0);
    }
    if (is_vertex) have_vertices = true;
    if (is_face) have_faces = true;
    std::vector<double> vals(e.props.size());
    std::vector<int> list;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      std::istringstream ss;
      if (!binary) {
        if (!next_line()) fail(file, lineno, "unexpected end of file in element " + e.name);
        ss.str(line);
      }
      const int at = binary ? 0 : lineno;  // binary data has no lines: errors name the row
      auto row = [&] { return e.name + " " + std::to_string(r) + ": "; };
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        auto read_one = [&](PlyType t) -> double {
          if (binary) {
            char buf[8];
            if (!in.read(buf, ply_size(t)))
              fail(file, 0, "unexpected end of binary data in element " + e.name);
            return ply_decode(t, buf);
          }
          double v;
          if (!(ss >> v)) fail(file, lineno, "expected a number for property " + p.name);
          return v;
        };
        if (p.is_list) {
          const double cnt = read_one(p.count_type);
          if (!(cnt >= 0 && cnt <= 1000) || cnt != std::floor(cnt))
            fail(file, at, row() + "bad list length " + number_text(cnt));
          const bool face_list = is_face && static_cast<int>(k) == iface;
          list.clear();
          for (int c = 0; c < static_cast<int>(cnt); ++c) {
            const double idx = read_one(p.type);
            if (!face_list) continue;
            // Checked as read: a uint of 4e9 must not become a negative int.
            if (!(idx >= 0 && idx < static_cast<double>(m.vertices.size())) || idx != std::floor(idx))
              fail(file, at, row() + "vertex index " + number_text(idx) + " out of range (" +
                                 std::to_string(m.vertices.size()) + " vertices)");
            list.push_back(static_cast<int>(idx));
          }
          if (face_list) {
            if (list.size() < 3) fail(file, at, row() + "a face needs at least three vertices");
            for (std::size_t c = 1; c + 1 < list.size(); ++c)
              m.triangles.emplace_back(list[0], list[c], list[c + 1]);
          }
        } else {
          vals[k] = read_one(p.type);
        }
      }
      if (!binary && !(ss >> std::ws).eof())
        fail(file, lineno, "unexpected text after the " + std::to_string(e.props.size()) +
                               " values of element " + e.name);
      if (is_vertex)
        m.vertices.push_back(checked_vertex(Eigen::Vector3d(vals[ix], vals[iy], vals[iz]), [&] {
          return InputSource{file.string(), at, "vertex " + std::to_string(r)};
        }));
    }
  }
  if (!have_vertices) fail(file, 0, "PLY file has no vertex element");
  if (!have_faces) fail(file, 0, "PLY file has no face element (point clouds are not meshes)");
  return m;
}

}  // namespace

TriangleMesh load_obj(const fs::path& file) { return reading(file, read_obj); }
TriangleMesh load_ply(const fs::path& file) { return reading(file, read_ply); }

TriangleMesh load_mesh(const fs::path& file) {
  const std::string ext = lower(file.extension().string());
  if (!fs::exists(file)) fail(file, 0, "file does not exist");
  if (ext == ".obj") return load_obj(file);
  if (ext == ".ply") return load_ply(file);
  fail(file, 0, "unknown mesh format '" + ext + "' (expected .obj or .ply)");
}

void transform_mesh(TriangleMesh& mesh, const Eigen::Affine3d& T, const fs::path& file, const std::string& what) {
  try {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      // In double: a float vertex times a scale may overflow the float range.
      mesh.vertices[i] = checked_vertex(T * mesh.vertices[i].cast<double>(), [&] {
        return InputSource{file.string(), 0, "vertex " + std::to_string(i) + " " + what};
      });
    }
  } catch (const InputError& e) {
    throw MeshError(e.what());
  }
}

}  // namespace augplan::sim
