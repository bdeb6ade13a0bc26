// Reading a config: the file into JSON (read_json_file: every malformed input refused with
// the file and the JSON position or key), then typed, path-aware reading of a JSON object:
// every getter names the full key in its error, and finish() rejects keys nobody asked for
// (typos must not pass silently).
#pragma once
#include <cstdint>
#include <limits>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config.hpp"

namespace shearcell {

inline constexpr int kMaxJsonDepth = 64;                     // nesting levels of objects and arrays
inline constexpr std::uint64_t kMaxConfigBytes = 64u << 20;  // a config file larger than this is refused

// Parses JSON text; throws ConfigError starting with `name` and naming the line and column (and
// the key, where there is one) for: a syntax error, content after the closing brace, nesting
// deeper than kMaxJsonDepth, a number beyond the range of a double (1e999), a duplicate key.
nlohmann::json parse_json_text(const std::string& text, const std::string& name);

// Reads and parses a config file; a missing or unreadable file, a directory or a file larger
// than kMaxConfigBytes is a ConfigError naming the file and the OS reason.
nlohmann::json read_json_file(const std::string& path);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double def);
  double number_required(const std::string& key);
  // An integer of the JSON (not 1.0, not 1e3) within [min, max], checked before any narrowing
  // (an unsigned value above the int64 range is refused, not wrapped).
  std::int64_t integer(const std::string& key, std::int64_t def,
                       std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max());
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key, const std::string& def);
  std::string choice(const std::string& key, const std::string& def,
                     std::initializer_list<const char*> allowed);
  JsonReader object(const std::string& key);         // {} when absent
  const nlohmann::json& raw(const std::string& key);  // marks the key as used
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  void finish() const;

  [[noreturn]] void fail(const std::string& k, const std::string& why) const;

 private:
  const nlohmann::json& get(const std::string& key);
  nlohmann::json j_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace shearcell
