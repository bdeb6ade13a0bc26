// A dashpot clamped at zero: f_n = max(elastic + gamma_n v_n, 0), so the law never attracts
// and the contact is free once the sum turns negative.
#pragma once
#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct ClampDashpot {
  static constexpr const char* name = "clamp";
  static constexpr const char* doc = "f_n = elastic + gamma_n v_n; where that would attract, f_n = 0";
  template <class T, class P>
  static T total(const P& p, T elastic, T vn) {
    const T sum = elastic + T(p.gamma_n) * vn;
    return select(sum < T(0.0), T(0.0), sum);
  }
};

}  // namespace shearcell
