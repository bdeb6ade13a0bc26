// No tangential force.
#pragma once
#include <string>

#include "model/laws/params.hpp"

namespace shearcell {

struct NoTangential {
  static constexpr const char* name = "none";
  static constexpr const char* doc = "no tangential force";
  static constexpr bool has_history = false;
  template <class T, class P>
  static T force(const P&, double, T, T, T&, double) {
    return T(0.0);
  }
  template <class P>
  static std::string check(const P&) {
    return "";
  }
};

}  // namespace shearcell
