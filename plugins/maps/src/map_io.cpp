// augplan maps — binary map file reader/writer (format in map_io.hpp).
#include "augplan/maps/map_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <tuple>
#include <fstream>

#include "augplan/runtime/runner.hpp"

namespace augplan::maps {
namespace {

constexpr char kMagic[8] = {'A', 'U', 'G', 'P', 'M', 'A', 'P', '\0'};
constexpr std::size_t kTsdfBytes = kVoxelsPerBlock * 11;
constexpr std::size_t kEsdfBytes = kVoxelsPerBlock * 6;

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& name) : b_(bytes), name_(name) {}
  template <typename T>
  T get(const char* what) {
    T v;
    need(sizeof v, what);
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void need(std::size_t n, const char* what) const {
    if (b_.size() - pos_ < n)
      throw MapFileError(name_ + ": truncated map file (while reading " + what + " at byte " + std::to_string(pos_) + ")");
  }
  std::size_t remaining() const { return b_.size() - pos_; }

 private:
  const std::string& b_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string serialize_map(const MapSnapshot& map) {
  std::string out;
  const MapInfo& info = map.info();
  out.append(kMagic, sizeof kMagic);
  put(out, kMapFileVersion);
  put(out, static_cast<std::uint32_t>(kVoxelsPerSide));
  put(out, info.voxel_size);
  put(out, info.truncation);
  put(out, info.max_distance);
  put(out, info.min_weight);
  put(out, static_cast<std::uint32_t>(info.has_color ? 1 : 0));
  put(out, static_cast<std::uint64_t>(map.blocks().size()));
  out.reserve(out.size() + map.blocks().size() * (14 + kTsdfBytes + kEsdfBytes));
  // Sorted by block index: the same map always gives the same bytes.
  std::vector<const BlockMap::value_type*> sorted;
  sorted.reserve(map.blocks().size());
  for (const auto& kv : map.blocks()) sorted.push_back(&kv);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) {
    return std::tie(a->first.z, a->first.y, a->first.x) < std::tie(b->first.z, b->first.y, b->first.x);
  });
  for (const auto* kv : sorted) {
    const BlockIndex& b = kv->first;
    const BlockPair& p = kv->second;
    put(out, b.x);
    put(out, b.y);
    put(out, b.z);
    put(out, static_cast<std::uint8_t>(p.tsdf ? 1 : 0));
    put(out, static_cast<std::uint8_t>(p.esdf ? 1 : 0));
    if (p.tsdf)
      for (const TsdfVoxel& v : p.tsdf->voxels) {
        put(out, v.distance);
        put(out, v.weight);
        out.append(reinterpret_cast<const char*>(v.color), 3);
      }
    if (p.esdf) {
      out.append(reinterpret_cast<const char*>(p.esdf->distance.data()), sizeof(float) * kVoxelsPerBlock);
      out.append(reinterpret_cast<const char*>(p.esdf->flags.data()), kVoxelsPerBlock);
      out.append(reinterpret_cast<const char*>(p.esdf->parent.data()), kVoxelsPerBlock);
    }
  }
  return out;
}

void save_map(const MapSnapshot& map, const std::filesystem::path& file) {
  write_file_atomically(file, serialize_map(map));
}

std::shared_ptr<const MapSnapshot> deserialize_map(const std::string& bytes, const std::string& name) {
  Reader r(bytes, name);
  r.need(sizeof kMagic, "the header");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw MapFileError(name + ": not an augplan map file (bad magic; expected \"AUGPMAP\")");
  r.get<std::array<char, 8>>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != kMapFileVersion)
    throw MapFileError(name + ": unsupported map file version " + std::to_string(version) + " (expected " +
                       std::to_string(kMapFileVersion) + ")");
  const auto vps = r.get<std::uint32_t>("block size");
  if (vps != static_cast<std::uint32_t>(kVoxelsPerSide))
    throw MapFileError(name + ": blocks of " + std::to_string(vps) + " voxels per side; this build uses " +
                       std::to_string(kVoxelsPerSide));
  MapInfo info;
  info.voxel_size = r.get<double>("voxel size");
  info.truncation = r.get<float>("truncation");
  info.max_distance = r.get<float>("max distance");
  info.min_weight = r.get<float>("min weight");
  info.has_color = r.get<std::uint32_t>("flags") & 1u;
  if (!(info.voxel_size > 0) || !(info.voxel_size < 1e3))
    throw MapFileError(name + ": invalid voxel size " + std::to_string(info.voxel_size));
  const auto n = r.get<std::uint64_t>("block count");
  if (n > r.remaining() / 14) throw MapFileError(name + ": truncated map file (header says " + std::to_string(n) + " blocks)");
  BlockMap blocks;
  blocks.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    BlockIndex b;
    b.x = r.get<std::int32_t>("block index");
    b.y = r.get<std::int32_t>("block index");
    b.z = r.get<std::int32_t>("block index");
    const auto has_tsdf = r.get<std::uint8_t>("block flags");
    const auto has_esdf = r.get<std::uint8_t>("block flags");
    if (has_tsdf > 1 || has_esdf > 1) throw MapFileError(name + ": corrupt block record " + std::to_string(k));
    BlockPair& p = blocks[b];
    if (has_tsdf) {
      r.need(kTsdfBytes, "TSDF voxels");
      auto t = std::make_shared<TsdfBlock>();
      for (TsdfVoxel& v : t->voxels) {
        v.distance = r.get<float>("voxel");
        v.weight = r.get<float>("voxel");
        for (auto& ch : v.color) ch = r.get<std::uint8_t>("voxel");
      }
      p.tsdf = std::move(t);
    }
    if (has_esdf) {
      r.need(kEsdfBytes, "ESDF voxels");
      auto e = std::make_shared<EsdfBlock>();
      for (float& d : e->distance) d = r.get<float>("ESDF");
      for (auto& f : e->flags) f = r.get<std::uint8_t>("ESDF") & ~kEsdfQueued;
      for (auto& q : e->parent) q = r.get<std::uint8_t>("ESDF");
      p.esdf = std::move(e);
    }
  }
  if (r.remaining() != 0) throw MapFileError(name + ": " + std::to_string(r.remaining()) + " unexpected bytes after the last block");
  return std::make_shared<MapSnapshot>(info, std::move(blocks));
}

namespace {
std::string read_whole_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw MapFileError(file.string() + ": is a folder, not a map file");
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw MapFileError(file.string() + ": cannot open map file");
  const std::streamoff size = in.tellg();
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw MapFileError(file.string() + ": cannot read map file");
  return bytes;
}
}  // namespace

std::shared_ptr<const MapSnapshot> load_map(const std::filesystem::path& file) {
  return deserialize_map(read_whole_file(file), file.string());
}

void check_map_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw MapFileError(file.string() + ": is a folder, not a map file");
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw MapFileError(file.string() + ": cannot open map file");
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw MapFileError(file.string() + ": cannot read map file");
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  // Exactly `n` bytes at `pos` (pread: no stream buffer refilled for 14-byte reads).
  auto read_at = [&](void* buf, std::size_t n, std::uint64_t pos) {
    return ::pread(fd, buf, n, static_cast<off_t>(pos)) == static_cast<ssize_t>(n);
  };
  // The header, parsed (and its errors worded) as deserialize_map does.
  constexpr std::size_t kHeader = 8 + 4 + 4 + 8 + 4 + 4 + 4 + 4 + 8;
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size, kHeader)), '\0');
  if (!read_at(head.data(), head.size(), 0)) throw MapFileError(file.string() + ": cannot read map file");
  if (head.size() < kHeader) {
    (void)deserialize_map(head, file.string());  // throws: truncated header / bad magic
    throw MapFileError(file.string() + ": truncated map file (header)");
  }
  std::uint64_t n = 0;
  std::memcpy(&n, head.data() + kHeader - 8, 8);
  {
    std::string probe = head.substr(0, kHeader - 8);
    const std::uint64_t zero = 0;
    probe.append(reinterpret_cast<const char*>(&zero), 8);
    (void)deserialize_map(probe, file.string());  // magic, version, block size, voxel size
  }
  // Block records: 14 bytes of index and flags, then the payload their flags announce.
  std::uint64_t pos = kHeader;
  for (std::uint64_t k = 0; k < n; ++k) {
    unsigned char rec[14];
    if (size - pos < 14 || !read_at(rec, 14, pos))
      throw MapFileError(file.string() + ": truncated map file (block " + std::to_string(k) + " of " + std::to_string(n) + ")");
    const unsigned has_tsdf = rec[12], has_esdf = rec[13];
    if (has_tsdf > 1 || has_esdf > 1) throw MapFileError(file.string() + ": corrupt block record " + std::to_string(k));
    const std::uint64_t payload = (has_tsdf ? kTsdfBytes : 0) + (has_esdf ? kEsdfBytes : 0);
    pos += 14;
    if (size - pos < payload)
      throw MapFileError(file.string() + ": truncated map file (block " + std::to_string(k) + " of " + std::to_string(n) + ")");
    pos += payload;
  }
  if (pos != size)
    throw MapFileError(file.string() + ": " + std::to_string(size - pos) + " unexpected bytes after the last block");
}

}  // namespace augplan::maps
