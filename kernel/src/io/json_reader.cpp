#include "io/json_reader.hpp"

#include <cmath>
#include <sstream>

namespace shearcell {

JsonReader::JsonReader(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
  if (!j_.is_object()) throw ConfigError((path_.empty() ? "config" : path_) + ": must be an object");
}

void require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw ConfigError(key + ": " + why);
}

void JsonReader::fail(const std::string& k, const std::string& why) const {
  throw ConfigError(key(k) + ": " + why);
}

bool JsonReader::has(const std::string& k) const { return j_.contains(k) && !j_.at(k).is_null(); }

const nlohmann::json& JsonReader::get(const std::string& k) {
  used_.insert(k);
  return j_.at(k);
}

const nlohmann::json& JsonReader::raw(const std::string& k) {
  if (!j_.contains(k)) fail(k, "missing value");
  return get(k);
}

double JsonReader::number(const std::string& k, double def) {
  used_.insert(k);
  if (!has(k)) return def;
  const auto& v = get(k);
  if (!v.is_number()) fail(k, "must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(k, "must be finite");
  return x;
}

double JsonReader::number_required(const std::string& k) {
  if (!has(k)) fail(k, "missing value");
  return number(k, 0);
}

long JsonReader::integer(const std::string& k, long def) {
  used_.insert(k);
  if (!has(k)) return def;
  const auto& v = get(k);
  if (!v.is_number_integer()) fail(k, "must be an integer, got " + v.dump());
  return v.get<long>();
}

bool JsonReader::boolean(const std::string& k, bool def) {
  used_.insert(k);
  if (!has(k)) return def;
  const auto& v = get(k);
  if (!v.is_boolean()) fail(k, "must be true or false, got " + v.dump());
  return v.get<bool>();
}

std::string JsonReader::string(const std::string& k, const std::string& def) {
  used_.insert(k);
  if (!has(k)) return def;
  const auto& v = get(k);
  if (!v.is_string()) fail(k, "must be a string, got " + v.dump());
  return v.get<std::string>();
}

std::string JsonReader::choice(const std::string& k, const std::string& def,
                               std::initializer_list<const char*> allowed) {
  const std::string s = string(k, def);
  std::ostringstream list;
  for (const char* a : allowed) {
    if (s == a) return s;
    list << (list.tellp() > 0 ? ", " : "") << '"' << a << '"';
  }
  fail(k, "must be one of " + list.str() + ", got \"" + s + "\"");
}

JsonReader JsonReader::object(const std::string& k) {
  used_.insert(k);
  if (!has(k)) return JsonReader(nlohmann::json::object(), key(k));
  const auto& v = get(k);
  if (!v.is_object()) fail(k, "must be an object, got " + v.dump());
  return JsonReader(v, key(k));
}

void JsonReader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (!used_.count(it.key())) fail(it.key(), "unknown key");
  }
}

}  // namespace shearcell
