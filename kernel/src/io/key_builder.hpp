// Builders for the entries of the key table (keys.cpp): number("contact.k_n", FIELD(c.contact.k_n))
// .unit("N m-1").def(352.1).gt(0).doc("..."). FIELD(expr) names the Config field a key fills;
// in element keys `i` is the element's index (FIELD(c.species[i].diameter)).
#pragma once
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/keys.hpp"

#define FIELD(...) [](::shearcell::Config & c, std::size_t i) -> auto& { \
  (void)i;                                                               \
  return __VA_ARGS__;                                                    \
}

namespace shearcell::keydef {

struct K {
  Key k;
  K& unit(std::string u) { return k.unit = std::move(u), *this; }
  K& doc(std::string d) { return k.doc = std::move(d), *this; }
  K& def(nlohmann::json v) {
    k.def = Key::Default::Value;
    k.value = std::move(v);
    return *this;
  }
  template <class F>
  K& derived(std::string text, F f) {
    k.def = Key::Default::Derived;
    k.derive_doc = std::move(text);
    k.derive = f;
    return *this;
  }
  K& required() { return k.def = Key::Default::Required, *this; }
  K& absent(std::string what_applies) {
    k.def = Key::Default::Absent;
    k.derive_doc = std::move(what_applies);
    return *this;
  }
  K& gt(double x) { return k.has_lo = true, k.lo_open = true, k.lo = x, *this; }
  K& ge(double x) { return k.has_lo = true, k.lo_open = false, k.lo = x, *this; }
  K& lt(double x) { return k.has_hi = true, k.hi_open = true, k.hi = x, *this; }
  K& le(double x) { return k.has_hi = true, k.hi_open = false, k.hi = x, *this; }
  K& exclusive(std::string other) { return k.exclusive = std::move(other), *this; }
  K& scene(std::string s) { return k.scenes.push_back(std::move(s)), *this; }  // call once per scene
  K& annotate(const std::string& name, nlohmann::json v) { return k.annotations[name] = std::move(v), *this; }
  K& omit() { return k.emit = Key::Emit::Omit, *this; }
  K& null_in_resolved() { return k.emit = Key::Emit::Null, *this; }
  operator Key() const { return k; }  // NOLINT: the table is a list of K
};

inline K make(std::string path, KeyType t) {
  K b;
  b.k.path = std::move(path);
  b.k.type = t;
  return b;
}

inline K object(std::string path, std::string doc) { return make(std::move(path), KeyType::Object).doc(std::move(doc)); }

// A list of objects held in a std::vector of Config; `length`: its length when absent (the
// elements then take their defaults), 0 for a list that is absent unless given.
template <class V>
K list(std::string path, V vec, std::size_t length) {
  K b = make(std::move(path), KeyType::List);
  b.k.resize = [vec](Config& c, std::size_t n) { vec(c, 0).resize(n); };
  b.k.size = [vec](const Config& c) { return vec(const_cast<Config&>(c), 0).size(); };
  b.k.default_length = length;
  return b;
}

template <class R>
K number(std::string path, R ref) {
  K b = make(std::move(path), KeyType::Number);
  b.k.set = [ref](Config& c, std::size_t i, const nlohmann::json& v) { ref(c, i) = v.get<double>(); };
  b.k.get = [ref](const Config& c, std::size_t i) { return nlohmann::json(ref(const_cast<Config&>(c), i)); };
  return b;
}

// Integers arrive as int64 already checked against the key's range, so the narrowing to the
// field's type cannot wrap.
template <class R>
K integer(std::string path, R ref) {
  K b = make(std::move(path), KeyType::Integer);
  b.k.set = [ref](Config& c, std::size_t i, const nlohmann::json& v) {
    auto& f = ref(c, i);
    f = static_cast<std::remove_reference_t<decltype(f)>>(v.get<std::int64_t>());
  };
  b.k.get = [ref](const Config& c, std::size_t i) { return nlohmann::json(ref(const_cast<Config&>(c), i)); };
  return b;
}

template <class R>
K boolean(std::string path, R ref) {
  K b = make(std::move(path), KeyType::Boolean);
  b.k.set = [ref](Config& c, std::size_t i, const nlohmann::json& v) { ref(c, i) = v.get<bool>(); };
  b.k.get = [ref](const Config& c, std::size_t i) { return nlohmann::json(ref(const_cast<Config&>(c), i)); };
  return b;
}

template <class R>
K string(std::string path, R ref) {
  K b = make(std::move(path), KeyType::String);
  b.k.set = [ref](Config& c, std::size_t i, const nlohmann::json& v) { ref(c, i) = v.get<std::string>(); };
  b.k.get = [ref](const Config& c, std::size_t i) { return nlohmann::json(ref(const_cast<Config&>(c), i)); };
  return b;
}

// One of `choices`. The field is a std::string holding the name, or an enum or integer
// holding the choice's index in `choices`.
template <class R>
K choice(std::string path, std::vector<KeyChoice> choices, R ref) {
  K b = make(std::move(path), KeyType::Choice);
  b.k.choices = choices;
  b.k.set = [ref, choices](Config& c, std::size_t i, const nlohmann::json& v) {
    auto& f = ref(c, i);
    using F = std::remove_reference_t<decltype(f)>;
    if constexpr (std::is_same_v<F, std::string>) {
      f = v.get<std::string>();
    } else {
      for (std::size_t q = 0; q < choices.size(); ++q)
        if (choices[q].name == v.get<std::string>()) f = static_cast<F>(q);
    }
  };
  b.k.get = [ref, choices](const Config& c, std::size_t i) {
    const auto& f = ref(const_cast<Config&>(c), i);
    using F = std::remove_cv_t<std::remove_reference_t<decltype(f)>>;
    if constexpr (std::is_same_v<F, std::string>) {
      return nlohmann::json(f);
    } else {
      return nlohmann::json(choices.at(static_cast<std::size_t>(f)).name);
    }
  };
  return b;
}

template <class RX, class RY>
K pair(std::string path, RX rx, RY ry) {
  K b = make(std::move(path), KeyType::Pair);
  b.k.set = [rx, ry](Config& c, std::size_t i, const nlohmann::json& v) {
    rx(c, i) = v.at(0).get<double>();
    ry(c, i) = v.at(1).get<double>();
  };
  b.k.get = [rx, ry](const Config& c, std::size_t i) {
    return nlohmann::json::array({rx(const_cast<Config&>(c), i), ry(const_cast<Config&>(c), i)});
  };
  return b;
}

}  // namespace shearcell::keydef
