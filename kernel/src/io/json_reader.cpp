#include "io/json_reader.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "io/os_file.hpp"

namespace shearcell {

namespace {

using json = nlohmann::json;

// Line and column (1-based) of byte offset `at` of text.
std::string where(const std::string& text, std::size_t at) {
  at = std::min(at, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t k = 0; k < at; ++k) {
    if (text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// The offset of the first bracket that opens level kMaxJsonDepth + 1, or npos. Strings (with
// their escapes) are skipped; the text need not be valid JSON.
std::size_t too_deep(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') ++k;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) return k;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return std::string::npos;
}

// Builds the document (iteratively) and knows the key path of every event, so that an error
// in a value can name its key.
class Builder {
 public:
  explicit Builder(json& root) : root_(root) {}

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const std::string&) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t&) {
    error_ = "binary values are not JSON";
    return false;
  }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = stack_.back();
    if (f.node->contains(k)) {
      error_ = path_with(k) + ": duplicate key";
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) {
    at_ = pos;
    // "[json.exception.parse_error.101] parse error at line 1, column 13: syntax error ...":
    // the position is given by the caller, so keep what follows it.
    const std::string m = e.what();
    auto cut = m.find("] ");
    std::string why = cut == std::string::npos ? m : m.substr(cut + 2);
    if (why.rfind("parse error", 0) == 0 && (cut = why.find(": ")) != std::string::npos) why = why.substr(cut + 2);
    if (e.id == 406) why = "number out of range of a double (" + why + ")";  // 1e999
    error_ = (stack_.empty() ? "" : path() + ": ") + why;
    return false;
  }

  const std::string& error() const { return error_; }
  std::size_t error_at() const { return at_; }  // the parser's byte count at a parse error

 private:
  struct Frame {
    json* node;
    std::string key;  // the current key of an object
  };
  // "fill.phi", "particles[2].mass": the key the next value belongs to (with_top_key false:
  // the path of the innermost container).
  std::string path(bool with_top_key = true) const {
    std::string p;
    for (std::size_t d = 0; d < stack_.size(); ++d) {
      const Frame& f = stack_[d];
      const bool top = d + 1 == stack_.size();
      if (f.node->is_array()) {
        // An open element has been placed already: its index is size() - 1.
        if (top && !with_top_key) break;
        p += "[" + std::to_string(top ? f.node->size() : f.node->size() - 1) + "]";
      } else if (!top || with_top_key) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p.empty() ? "config" : p;
  }
  std::string path_with(const std::string& k) const {
    const std::string p = path(false);
    return p == "config" ? k : p + "." + k;
  }
  json* place(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(v));
      return &f.node->back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& v) {
    if (stack_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      error_ = path() + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    json* node = place(std::move(v));
    stack_.push_back({node, ""});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  json& root_;
  std::vector<Frame> stack_;
  std::string error_;
  std::size_t at_ = std::string::npos;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& name) {
  const std::size_t deep = too_deep(text);
  if (deep != std::string::npos)
    throw ConfigError(name + ": not valid JSON at " + where(text, deep) + ": nested deeper than " +
                      std::to_string(kMaxJsonDepth) + " levels");
  json root;
  Builder sax(root);
  if (!json::sax_parse(text, &sax, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false)) {
    const std::size_t at = sax.error_at();
    const std::string pos = at == std::string::npos ? "" : " at " + where(text, at > 0 ? at - 1 : 0);
    throw ConfigError(name + ": not valid JSON" + pos + ": " + (sax.error().empty() ? "parse error" : sax.error()));
  }
  return root;
}

json read_json_file(const std::string& path) {
  std::string text, why;
  if (!read_file(path, text, why, kMaxConfigBytes)) throw ConfigError(path + ": cannot read: " + why);
  return parse_json_text(text, path);
}

JsonReader::JsonReader(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
  if (!j_.is_object()) throw ConfigError((path_.empty() ? "config" : path_) + ": must be an object");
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

std::int64_t JsonReader::integer(const std::string& k, std::int64_t def, std::int64_t min, std::int64_t max) {
  used_.insert(k);
  if (!has(k)) return def;
  const auto& v = get(k);
  if (!v.is_number_integer()) fail(k, "must be an integer, got " + v.dump());
  const std::string range = "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v.dump();
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    fail(k, range);
  const std::int64_t x = v.get<std::int64_t>();
  if (x < min || x > max) fail(k, range);
  return x;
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
