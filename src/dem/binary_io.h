// Byte buffers for the binary files of the core (bed files, checkpoints): a writer appending
// plain values and arrays, a reader that checks every length against the bytes left before it
// allocates, and the FNV-1a checksum both files end with.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "dem/types.h"

namespace tillage::dem {

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ull);

// Values copied as bytes: arithmetic types and Eigen's fixed-size vectors and quaternions (their
// storage is the coefficients alone).
template <class T>
constexpr bool is_plain_value() {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) return true;
  else if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, Quat>) return true;
  else return false;
}

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(is_plain_value<T>(), "ByteWriter::put: not a plain value");
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(is_plain_value<T>(), "ByteWriter::put_vector: not an array of plain values");
    put<uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_bytes(const void* data, size_t n) { buf_.append(static_cast<const char*>(data), n); }
  void put_string(const std::string& s) {
    put<uint64_t>(s.size());
    buf_.append(s);
  }
  std::string& bytes() { return buf_; }

 private:
  std::string buf_;
};

// Reads what a ByteWriter wrote. Every failure is a ConfigError that starts with `what` (e.g.
// "bed file results/x.tsbed") and says what was wrong.
class ByteReader {
 public:
  ByteReader(const char* data, size_t size, std::string what) : data_(data), size_(size), what_(std::move(what)) {}
  template <class T>
  T get() {
    static_assert(is_plain_value<T>(), "ByteReader::get: not a plain value");
    need(1, sizeof(T));
    T v;
    std::memcpy(static_cast<void*>(&v), data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    static_assert(is_plain_value<T>(), "ByteReader::get_vector: not an array of plain values");
    const uint64_t n = get<uint64_t>();
    need(n, sizeof(T));
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), data_ + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  // An array whose length must be `expected`; `name` says which one in the error.
  template <class T>
  void get_vector(std::vector<T>& v, uint64_t expected, const std::string& name) {
    get_vector(v);
    if (v.size() != expected)
      throw ConfigError(what_ + ": inconsistent length of " + name + ": " + std::to_string(v.size()) + " entries, expected " +
                        std::to_string(expected));
  }
  std::string get_string() {
    const uint64_t n = get<uint64_t>();
    need(n, 1);
    std::string s(data_ + pos_, n);
    pos_ += n;
    return s;
  }
  void skip(uint64_t n) {
    need(n, 1);
    pos_ += n;
  }
  size_t position() const { return pos_; }
  size_t remaining() const { return size_ - pos_; }
  const std::string& what() const { return what_; }

 private:
  // count items of `size` bytes must fit in what is left (checked without overflowing).
  void need(uint64_t count, size_t size) const {
    if (count > (size_ - pos_) / size)
      throw ConfigError(what_ + " is truncated or corrupted: " + std::to_string(count) + " x " + std::to_string(size) +
                        " bytes wanted at byte " + std::to_string(pos_) + " of " + std::to_string(size_));
  }
  const char* data_;
  size_t size_;
  std::string what_;
  size_t pos_ = 0;
};

// The whole file; ConfigError naming it if it cannot be read.
std::string read_file_bytes(const std::string& path, const std::string& what);

}  // namespace tillage::dem
