// Flush-to-zero and denormals-are-zero while the kernel steps (docs/speed.md, "A packing at
// rest").
//
// Why: below v_reg the regularised bottom friction multiplies a resting disk's velocity by
// (1 - mu_b g dt / v_reg) every step. In a packing that does not shear the velocities decay
// geometrically, reach the subnormal range (< 2.2e-308 m/s; in the single-precision friction
// coefficient already below ~1e-19 m/s) and stay there: once subnormal, the product rounds
// back to the same value. Every operation on a subnormal then takes a slow microcode path
// (13x slower steps measured on a Skylake-SP, 1.6x on Zen 5).
//
// The fix is at the floating-point level, not a new physical rule: with FTZ (MXCSR bit 15) a
// result below the smallest normal number is written as 0, and with DAZ (bit 6) such an input
// is read as 0. A disk whose speed falls below 2.2e-308 m/s is then exactly at rest, which no
// physical observable can distinguish; no value of normal size changes, so a run that never
// produces a subnormal gives the same bits as before. Both modes are deterministic on every
// x86-64 CPU, so results stay the same bits on every machine and a resumed run stays
// bit-identical (the stepper sets the mode for every batch of steps it runs, whichever thread
// calls it, and restores the caller's mode afterwards, so code outside the time step, such as
// the tests and the HDF5 writer, sees the default IEEE behaviour).
#pragma once

#if defined(__SSE2__) || defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#define SHEARCELL_HAVE_MXCSR 1
#endif

namespace shearcell {

class FlushSubnormals {
 public:
#if defined(SHEARCELL_HAVE_MXCSR)
  static constexpr unsigned kFtz = 1u << 15, kDaz = 1u << 6;
  FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFtz | kDaz); }
  ~FlushSubnormals() { _mm_setcsr(saved_); }
  static bool active() { return (_mm_getcsr() & (kFtz | kDaz)) == (kFtz | kDaz); }

 private:
  unsigned saved_;
#else
  // Other architectures: no flush mode is set (a resting packing may then run slower there).
  FlushSubnormals() = default;
  static bool active() { return false; }
#endif
 public:
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;
};

}  // namespace shearcell
