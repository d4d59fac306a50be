#include "dem/binary_io.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace tillage::dem {

uint64_t fnv1a(const void* data, size_t n, uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string read_file_bytes(const std::string& path, const std::string& what) {
  // A directory opens as a stream on Linux and fails only when read (with an ios_base::failure).
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw ConfigError("cannot open " + what + " " + path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open " + what + " " + path);
  try {
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {
    throw ConfigError("cannot read " + what + " " + path + ": " + e.what());
  }
}

}  // namespace tillage::dem
