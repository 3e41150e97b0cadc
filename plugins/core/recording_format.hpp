// The .aprec recording format shared by core.recorder and core.replay:
//   "AUGPREC1"  u64 type-name length, type name
//   then records: i64 tick, u64 payload length, payload (augplan::encode_message)
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace augplan::core {

inline constexpr char kRecordingMagic[8] = {'A', 'U', 'G', 'P', 'R', 'E', 'C', '1'};
inline constexpr std::uint64_t kMaxTypeNameLength = 256;

/// Reads the header of a recording and returns its message type. Throws std::runtime_error
/// naming `path` (a folder, a file that cannot be opened, bad magic, a truncated or corrupt header).
inline std::string read_recording_header(std::ifstream& in, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a folder, not a recording (expected an .aprec file)");
  if (!in.is_open()) throw std::runtime_error(path + ": cannot open recording");
  char magic[8] = {};
  in.read(magic, 8);
  if (!in || std::string(magic, 8) != std::string(kRecordingMagic, 8))
    throw std::runtime_error(path + " is not an augplan recording (bad magic; expected \"AUGPREC1\")");
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in) throw std::runtime_error(path + ": truncated recording header (the file ends inside the type-name length)");
  if (n == 0 || n > kMaxTypeNameLength)
    throw std::runtime_error(path + ": corrupt recording header (type-name length " + std::to_string(n) +
                             ", expected 1 .. " + std::to_string(kMaxTypeNameLength) + ")");
  std::string type(n, '\0');
  in.read(type.data(), static_cast<std::streamsize>(n));
  if (!in) throw std::runtime_error(path + ": truncated recording header (the file ends inside the type name)");
  return type;
}

}  // namespace augplan::core
