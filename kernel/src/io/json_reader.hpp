// Typed, path-aware reading of a JSON object: every getter names the full key in its
// error, and finish() rejects keys nobody asked for (typos must not pass silently).
#pragma once
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config.hpp"

namespace shearcell {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double def);
  double number_required(const std::string& key);
  long integer(const std::string& key, long def);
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

// Range checks that name the key.
void require(bool ok, const std::string& key, const std::string& why);

}  // namespace shearcell
