// No tangential force.
#pragma once
#include <string>

#include "model/laws/params.hpp"

namespace shearcell {

struct NoTangential {
  static constexpr const char* name = "none";
  static constexpr const char* doc = "no tangential force";
  static constexpr bool has_history = false;
  template <class T>
  static T force(const ContactParams&, double, T, T, T&, double) {
    return T(0.0);
  }
  static std::string check(const ContactParams&) { return ""; }
};

}  // namespace shearcell
