// Little-endian raw dumps for checkpoints: the same machine writes and reads them, and a
// checkpoint is only ever read by the binary that wrote it (the config hash is checked).
#pragma once
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace shearcell {

class BinWriter {
 public:
  explicit BinWriter(std::ostream& o) : o_(o) {}
  template <class T>
  void pod(const T& v) { o_.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
  template <class T>
  void vec(const std::vector<T>& v) { vec(v, 0, v.size()); }
  template <class T>
  void vec(const std::vector<T>& v, std::size_t from, std::size_t to) {
    pod<std::uint64_t>(to - from);
    if (to > from) o_.write(reinterpret_cast<const char*>(v.data() + from), static_cast<std::streamsize>((to - from) * sizeof(T)));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    o_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& o_;
};

class BinReader {
 public:
  explicit BinReader(std::istream& i) : i_(i) {}
  template <class T>
  T pod() {
    T v{};
    i_.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!i_) throw std::runtime_error("checkpoint is truncated");
    return v;
  }
  template <class T>
  void vec(std::vector<T>& v, bool append = false) {
    const auto n = pod<std::uint64_t>();
    const std::size_t at = append ? v.size() : 0;
    v.resize(at + n);
    if (n) i_.read(reinterpret_cast<char*>(v.data() + at), static_cast<std::streamsize>(n * sizeof(T)));
    if (!i_) throw std::runtime_error("checkpoint is truncated");
  }
  std::string str() {
    std::string s(pod<std::uint64_t>(), '\0');
    i_.read(s.data(), static_cast<std::streamsize>(s.size()));
    if (!i_) throw std::runtime_error("checkpoint is truncated");
    return s;
  }

 private:
  std::istream& i_;
};

}  // namespace shearcell
