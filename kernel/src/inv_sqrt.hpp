// 1/sqrt(x) to double precision without the divider. On the machines we run on, a scalar
// sqrt plus divide has a throughput of ~12 cycles and was the bottleneck of the force pass;
// a single-precision estimate refined by three Newton steps costs ~12 pipelined multiplies.
// Relative error: the SSE estimate is within 1.5 * 2^-12; each step squares it (times 3/2),
// 3.7e-4 -> 2e-7 -> 6e-14 -> below double rounding, so the result is within a few ulp of
// 1 / std::sqrt(x) (tested in test_inv_sqrt.cpp). Valid for the normal range of float
// (1e-37 < x < 1e37), far beyond any squared distance in metres here.
#pragma once
#include <cmath>
#if defined(__SSE__)
#include <immintrin.h>
#endif

namespace shearcell {

inline double inv_sqrt(double x) {
#if defined(__SSE__)
  const float e = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(static_cast<float>(x))));
  double y = e;
  const double h = 0.5 * x;
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  return y;
#else
  return 1.0 / std::sqrt(x);
#endif
}

}  // namespace shearcell
