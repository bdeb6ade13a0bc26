// Whole-file reads and writes and a scratch folder, for the tests that compare or damage the
// files a run writes byte for byte.
#pragma once
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace shearcell::testing {

// The file's bytes; empty when it cannot be read (the comparison that follows then fails).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline void spit(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

// A fresh, empty folder under the system's temporary one, removed with everything in it.
struct TempDir {
  std::filesystem::path p;
  explicit TempDir(const char* name) : p(std::filesystem::temp_directory_path() / name) {
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
  }
  ~TempDir() { std::filesystem::remove_all(p); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const char* f) const { return (p / f).string(); }
};

}  // namespace shearcell::testing
