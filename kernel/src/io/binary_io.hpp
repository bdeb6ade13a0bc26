// Byte streams for checkpoints (io/checkpoint.hpp): little-endian raw values, each vector
// preceded by its element count. The reader works on bytes already in memory and checks every
// count against the bytes that remain BEFORE it allocates, so a damaged or hostile file can
// make it throw (DamagedFile, naming the file and the field) but never over-read or allocate
// more than the file holds.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "io/os_file.hpp"

namespace shearcell {

static_assert(sizeof(double) == 8 && sizeof(float) == 4, "checkpoints store IEEE doubles and floats");

class ByteWriter {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) { vec(v, 0, v.size()); }
  template <class T>
  void vec(const std::vector<T>& v, std::size_t from, std::size_t to) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod<std::uint64_t>(to - from);
    if (to > from) raw(v.data() + from, (to - from) * sizeof(T));
  }
  void raw(const void* p, std::size_t n) { s_.append(static_cast<const char*>(p), n); }
  std::string& bytes() { return s_; }

 private:
  std::string s_;
};

class ByteReader {
 public:
  // file: named in every error; data, n: the bytes to read (not owned).
  ByteReader(std::string file, const char* data, std::size_t n) : file_(std::move(file)), p_(data), left_(n) {}

  template <class T>
  T pod(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    take(&v, sizeof(T), what);
    return v;
  }
  // A vector of `expected` elements (any count if expected < 0); the count is checked against
  // the expectation and against the bytes left before anything is allocated.
  template <class T>
  std::vector<T> vec(const char* what, long long expected = -1) {
    const auto n = pod<std::uint64_t>(what);
    if (expected >= 0 && n != static_cast<std::uint64_t>(expected))
      fail(std::string(what) + ": " + std::to_string(n) + " elements, expected " + std::to_string(expected));
    if (n > left_ / sizeof(T))
      fail(std::string(what) + ": " + std::to_string(n) + " elements of " + std::to_string(sizeof(T)) +
           " bytes, but only " + std::to_string(left_) + " bytes are left (truncated or damaged)");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n) take(v.data(), static_cast<std::size_t>(n) * sizeof(T), what);
    return v;
  }
  void take(void* out, std::size_t n, const char* what) {
    if (n > left_) fail(std::string(what) + ": " + std::to_string(n) + " bytes needed, " + std::to_string(left_) + " left (truncated)");
    std::memcpy(out, p_, n);
    p_ += n;
    left_ -= n;
  }
  std::size_t left() const { return left_; }
  [[noreturn]] void fail(const std::string& why) const { throw DamagedFile(file_ + ": " + why); }

 private:
  std::string file_;
  const char* p_;
  std::size_t left_;
};

}  // namespace shearcell
