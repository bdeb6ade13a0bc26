// Four doubles in one AVX2 register, with just the operations the contact law needs, so
// that contact_law.hpp is written once and evaluated either on one contact (double) or
// on four at a time (V4). Every operation is the same IEEE operation in both forms
// (no fused multiply-add, correctly rounded sqrt and divide, min/max with the same
// operand order), so a contact gets the same bits whichever path evaluates it.
#pragma once
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#define SHEARCELL_SIMD4 1
#endif

namespace shearcell {

// Scalar forms. min/max return the second operand on ties and NaN, as the x86 vector
// instructions do, so both forms agree bit for bit (std::min/std::max do the opposite).
inline double vmin(double a, double b) { return a < b ? a : b; }
inline double vmax(double a, double b) { return a > b ? a : b; }
inline float vmin(float a, float b) { return a < b ? a : b; }
inline float vmax(float a, float b) { return a > b ? a : b; }
inline double vabs(double a) { return std::fabs(a); }
inline double vsqrt(double a) { return std::sqrt(a); }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double masked(bool m, double a) { return m ? a : 0.0; }

#if defined(SHEARCELL_SIMD4)
struct M4 {
  __m256d m;
};
struct V4 {
  __m256d v;
  V4() = default;
  V4(__m256d x) : v(x) {}                         // NOLINT: implicit by design
  V4(double x) : v(_mm256_set1_pd(x)) {}          // NOLINT: scalars broadcast
};
inline V4 operator+(V4 a, V4 b) { return _mm256_add_pd(a.v, b.v); }
inline V4 operator-(V4 a, V4 b) { return _mm256_sub_pd(a.v, b.v); }
inline V4 operator*(V4 a, V4 b) { return _mm256_mul_pd(a.v, b.v); }
inline V4 operator/(V4 a, V4 b) { return _mm256_div_pd(a.v, b.v); }
inline V4 operator-(V4 a) { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
inline M4 operator<(V4 a, V4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline M4 operator>(V4 a, V4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline V4 vmin(V4 a, V4 b) { return _mm256_min_pd(a.v, b.v); }
inline V4 vmax(V4 a, V4 b) { return _mm256_max_pd(a.v, b.v); }
inline V4 vabs(V4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
inline V4 vsqrt(V4 a) { return _mm256_sqrt_pd(a.v); }
inline V4 select(M4 m, V4 a, V4 b) { return _mm256_blendv_pd(b.v, a.v, m.m); }
inline V4 masked(M4 m, V4 a) { return _mm256_and_pd(m.m, a.v); }
// The largest of the four lanes.
inline double hmax(V4 a) {
  alignas(32) double l[4];
  _mm256_store_pd(l, a.v);
  return vmax(vmax(l[0], l[1]), vmax(l[2], l[3]));
}
#endif

}  // namespace shearcell
