// The disk-disk part of the force pass: every entry of the half table, four at a time.
//
// Why it looks like this (measured on the 2911-disk reference cell, see README "Speed"):
// the scalar loop spent ~29 cycles per table entry on its ~80 instructions, so the only
// large win is to do four contacts per instruction. That needs
//  - the disks packed as one 64-byte record (position, velocity, spin term, radius), so
//    the four partners of a block come in with two loads each instead of 12 gathers
//    (AVX2 gathers cost more than scalar loads on the machines we measured);
//  - one flat loop over the entries (row[k], nbr[k]) rather than a loop per disk, so
//    blocks of four are full;
//  - no branch on contact: a fifth of the entries (of the near list; two fifths of the
//    full table, with spring history) do not touch, in no predictable order; they are
//    evaluated and masked to zero force (r2 > 0 for them, so nothing is 0 * inf);
//  - forces summed into a packed (fx, fy, torque) record per disk, one vector add per
//    partner, in entry order, so the sum does not depend on how entries fall into blocks.
// The last ne % 4 entries, and machines without AVX2, take the scalar form. Both widths
// evaluate one function (evaluate(), and contact_law.hpp under it) and add to the sums in
// entry order, so they give the same bits (test_pair_pass.cpp). An eight-wide AVX-512
// form of the same pass measured 5% slower on the reference cell (AMD EPYC, Zen 5), so
// there is none.
#pragma once
#include <cstdint>
#include <type_traits>
#include <vector>

#include "model/contact_law.hpp"
#include "model/state.hpp"

namespace shearcell {

struct alignas(64) PackedDisk {
  double x, y, ux, uy;  // position, velocity seen by the forces
  double wa, a;         // spin times radius, radius
  double pad0, pad1;
};

struct alignas(32) PackedForce {
  double fx, fy, tq, pad;
};

#if defined(SHEARCELL_SIMD4)
// Writes four consecutive records from the lanes of six vectors (disk i + l in lane l).
inline void store_packed4(PackedDisk* P, __m256d X, __m256d Y, __m256d U, __m256d V, __m256d WA, __m256d A) {
  const __m256d t0 = _mm256_unpacklo_pd(X, Y), t1 = _mm256_unpackhi_pd(X, Y);
  const __m256d t2 = _mm256_unpacklo_pd(U, V), t3 = _mm256_unpackhi_pd(U, V);
  _mm256_store_pd(&P[0].x, _mm256_permute2f128_pd(t0, t2, 0x20));
  _mm256_store_pd(&P[1].x, _mm256_permute2f128_pd(t1, t3, 0x20));
  _mm256_store_pd(&P[2].x, _mm256_permute2f128_pd(t0, t2, 0x31));
  _mm256_store_pd(&P[3].x, _mm256_permute2f128_pd(t1, t3, 0x31));
  const __m256d q0 = _mm256_unpacklo_pd(WA, A), q1 = _mm256_unpackhi_pd(WA, A);
  _mm_store_pd(&P[0].wa, _mm256_castpd256_pd128(q0));
  _mm_store_pd(&P[1].wa, _mm256_castpd256_pd128(q1));
  _mm_store_pd(&P[2].wa, _mm256_extractf128_pd(q0, 1));
  _mm_store_pd(&P[3].wa, _mm256_extractf128_pd(q1, 1));
}
#endif

// The packed copy of the disks and the force sums, one per chunk of the pass
// (numerics/chunks.hpp). Invariants between force passes: every sum is all zero (the pass
// that reads them zeroes them), and `disk_valid` says whether `disk` matches the disks'
// current state (set by an integrator that packs as it moves the disks, cleared by the force
// pass, so any other writer of the state forces a pack).
struct PairScratch {
  std::vector<PackedDisk> disk;
  std::vector<PackedForce> force;  // chunk 0's sums, which the wall contacts add to as well
  std::vector<PackedForce> more;   // chunks 1 .. chunks - 1, n disks each
  int chunks = 1;
  bool disk_valid = false;
  void resize(std::size_t n, int n_chunks = 1) {
    chunks = n_chunks;
    disk.assign(n, PackedDisk{});
    force.assign(n, PackedForce{});
    more.assign(n * static_cast<std::size_t>(n_chunks - 1), PackedForce{});
    disk_valid = false;
  }
  PackedForce* sums(int c) { return c == 0 ? force.data() : more.data() + static_cast<std::size_t>(c - 1) * disk.size(); }
  // Copies the disks (with the velocities the forces see) into `disk`.
  void pack(const Disks& d) {
    const std::size_t n = d.n;
    PackedDisk* __restrict P = disk.data();
    const double *x = d.x.data(), *y = d.y.data(), *ux = d.ux.data(), *uy = d.uy.data(), *uw = d.uw.data(),
                 *a = d.radius.data();
    std::size_t i = 0;
#if defined(SHEARCELL_SIMD4)
    for (; i + 4 <= n; i += 4) {
      const __m256d A = _mm256_loadu_pd(a + i);
      store_packed4(P + i, _mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i), _mm256_loadu_pd(ux + i),
                    _mm256_loadu_pd(uy + i), _mm256_mul_pd(_mm256_loadu_pd(uw + i), A), A);
    }
#endif
    for (; i < n; ++i) P[i] = {x[i], y[i], ux[i], uy[i], uw[i] * a[i], a[i], 0.0, 0.0};
    disk_valid = true;
  }
};

// What a recording step wants to know about each touching disk-disk contact.
struct PairRecord {
  std::int32_t i, j;
  double nx, ny, delta, fn, ft;
};

struct NoRecord {
  void operator()(const PairRecord&) const {}
};

namespace pair_detail {

// One entry (T = double) or four (T = V4), lane by lane: the separation and relative
// velocity of j from i, and what the law needs of each partner.
template <class T>
struct PairLanes {
  T dx, dy, dux, duy;  // x_j - x_i, ..., u_j - u_i
  T ai, aj, wsum;      // radii, and w_i a_i + w_j a_j
};

template <class T, class M>
struct Evaluated {
  M touch;
  T nx, ny, delta, fn, ft, Fx, Fy;  // Fx, Fy: force on i
};

// The contact of one entry: geometry, law, and the mask for non-touching entries.
// h is the spring elongation, read and written only by a law with history.
template <class CL, class T>
inline auto evaluate(const ContactParams& p, double mu, double dt, const PairLanes<T>& L, T& h) {
  const T dx = L.dx, dy = L.dy, sum = L.ai + L.aj;
  const T r2 = dx * dx + dy * dy;
  const auto touch = r2 < sum * sum;
  // 1/dist as dist / r2: the divide runs beside the sqrt instead of after it, which
  // shortens the longest dependency chain of the pass by ~10 cycles.
  const T dist = vsqrt(r2), inv = dist * (T(1.0) / r2);
  const T nx = dx * inv, ny = dy * inv, delta = sum - dist;
  // The relative speeds (of i from j) projected on the unnormalised (dx, dy) while the
  // sqrt and divide run, then one multiply by 1/dist: again a shorter chain.
  const T ux = -L.dux, uy = -L.duy;
  const T vn = (ux * dx + uy * dy) * inv, vt = (-ux * dy + uy * dx) * inv + L.wsum;
  // Masking f_n before the tangential law makes its cap mu f_n zero, so f_t is zero too.
  const T fn = masked(touch, normal_force<CL>(p, delta, vn));
  const T ft = tangential_force<CL>(p, mu, fn, vt, h, dt);
  if constexpr (CL::has_history) h = masked(touch, h);
  const T Fx = -fn * nx - ft * ny, Fy = -fn * ny + ft * nx;
  return Evaluated<T, decltype(touch)>{touch, nx, ny, delta, fn, ft, Fx, Fy};
}

// One entry, scalar. hist is the entry's spring elongation (laws with history only).
template <class CL, class Rec>
inline double one_pair(const ContactParams& p, double mu, double dt, const PackedDisk* P, PackedForce* F,
                       std::int32_t i, std::int32_t j, double* hist, Rec&& rec) {
  constexpr bool kHist = CL::has_history;
  const PackedDisk& a = P[i];
  const PackedDisk& b = P[j];
  PackedForce& fi = F[i];
  PackedForce& fj = F[j];
  double h = kHist ? *hist : 0.0;
  const auto e = evaluate<CL>(
      p, mu, dt, PairLanes<double>{b.x - a.x, b.y - a.y, b.ux - a.ux, b.uy - a.uy, a.a, b.a, a.wa + b.wa}, h);
  if constexpr (kHist) *hist = h;
  fi.fx = fi.fx + e.Fx;
  fi.fy = fi.fy + e.Fy;
  fi.tq = fi.tq + a.a * e.ft;
  fj.fx = fj.fx + -e.Fx;
  fj.fy = fj.fy + -e.Fy;
  fj.tq = fj.tq + b.a * e.ft;
  if (e.touch) rec(PairRecord{i, j, e.nx, e.ny, e.delta, e.fn, e.ft});
  return e.delta;
}

#if defined(SHEARCELL_SIMD4)
// Rows a0..a3 of four doubles -> columns.
inline void transpose4(__m256d a0, __m256d a1, __m256d a2, __m256d a3, __m256d& c0, __m256d& c1,
                       __m256d& c2, __m256d& c3) {
  const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1);
  const __m256d t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Four entries: the (x, y, ux, uy) rows are subtracted before the transpose (one
// transpose instead of two), the (wa, a) halves are interleaved per side.
inline PairLanes<V4> load4(const PackedDisk* P, const std::int32_t* ri, const std::int32_t* rj) {
  const double* i0 = &P[ri[0]].x;
  const double* i1 = &P[ri[1]].x;
  const double* i2 = &P[ri[2]].x;
  const double* i3 = &P[ri[3]].x;
  const double* j0 = &P[rj[0]].x;
  const double* j1 = &P[rj[1]].x;
  const double* j2 = &P[rj[2]].x;
  const double* j3 = &P[rj[3]].x;
  PairLanes<V4> l;
  __m256d c0, c1, c2, c3;
  transpose4(_mm256_sub_pd(_mm256_load_pd(j0), _mm256_load_pd(i0)), _mm256_sub_pd(_mm256_load_pd(j1), _mm256_load_pd(i1)),
             _mm256_sub_pd(_mm256_load_pd(j2), _mm256_load_pd(i2)), _mm256_sub_pd(_mm256_load_pd(j3), _mm256_load_pd(i3)),
             c0, c1, c2, c3);
  l.dx = c0, l.dy = c1, l.dux = c2, l.duy = c3;
  // (wa, a) of lanes 0 and 2, and of lanes 1 and 3, then interleave.
  auto halves = [](const double* p0, const double* p1, const double* p2, const double* p3, __m256d& wa, __m256d& a) {
    const __m256d q02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(p0 + 4)), _mm_load_pd(p2 + 4), 1);
    const __m256d q13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(p1 + 4)), _mm_load_pd(p3 + 4), 1);
    wa = _mm256_unpacklo_pd(q02, q13);
    a = _mm256_unpackhi_pd(q02, q13);
  };
  __m256d wai, ai, waj, aj;
  halves(i0, i1, i2, i3, wai, ai);
  halves(j0, j1, j2, j3, waj, aj);
  l.ai = ai, l.aj = aj, l.wsum = _mm256_add_pd(wai, waj);
  return l;
}

inline void add_force(PackedForce* F, std::int32_t i, __m256d v) {
  double* f = &F[i].fx;
  _mm256_store_pd(f, _mm256_add_pd(_mm256_load_pd(f), v));
}

// Adds (Fx, Fy, Ti) to the i of four entries and (-Fx, -Fy, Tj) to their j, in entry
// order (i then j), as one_pair does.
inline void scatter4(PackedForce* F, const std::int32_t* ri, const std::int32_t* rj, V4 Fx, V4 Fy, V4 Ti, V4 Tj) {
  __m256d ei0, ei1, ei2, ei3, ej0, ej1, ej2, ej3;
  const __m256d zero = _mm256_setzero_pd();
  transpose4(Fx.v, Fy.v, Ti.v, zero, ei0, ei1, ei2, ei3);
  transpose4((-Fx).v, (-Fy).v, Tj.v, zero, ej0, ej1, ej2, ej3);
  add_force(F, ri[0], ei0);
  add_force(F, rj[0], ej0);
  add_force(F, ri[1], ei1);
  add_force(F, rj[1], ej1);
  add_force(F, ri[2], ei2);
  add_force(F, rj[2], ej2);
  add_force(F, ri[3], ei3);
  add_force(F, rj[3], ej3);
}
#endif

}  // namespace pair_detail

// Adds the disk-disk forces of the entries (row[k], nbr[k]) to F and returns the largest
// overlap (negative if nothing touches). rec(PairRecord) is called for every touching
// contact, in entry order; NoRecord for steps that record nothing.
template <class CL, class Rec>
double pair_pass(const ContactParams& p, double mu, double dt, const PackedDisk* P, PackedForce* F,
                 const std::int32_t* row, const std::int32_t* nbr, double* hist, std::size_t ne, Rec&& rec) {
  constexpr bool kHist = CL::has_history;
  double maxd = -1e300;
  std::size_t k = 0;
#if defined(SHEARCELL_SIMD4)
  using namespace pair_detail;
  V4 vmaxd(-1e300);
  alignas(32) double o_nx[4], o_ny[4], o_d[4], o_fn[4], o_ft[4];
  for (; k + 4 <= ne; k += 4) {
    const PairLanes<V4> L = load4(P, row + k, nbr + k);
    V4 h = kHist ? V4(_mm256_loadu_pd(hist + k)) : V4(0.0);
    const auto e = evaluate<CL>(p, mu, dt, L, h);
    if constexpr (kHist) _mm256_storeu_pd(hist + k, h.v);
    vmaxd = vmax(vmaxd, e.delta);
    scatter4(F, row + k, nbr + k, e.Fx, e.Fy, L.ai * e.ft, L.aj * e.ft);
    if constexpr (!std::is_same_v<std::decay_t<Rec>, NoRecord>) {
      const int on = _mm256_movemask_pd(e.touch.m);
      _mm256_store_pd(o_nx, e.nx.v);
      _mm256_store_pd(o_ny, e.ny.v);
      _mm256_store_pd(o_d, e.delta.v);
      _mm256_store_pd(o_fn, e.fn.v);
      _mm256_store_pd(o_ft, e.ft.v);
      for (int l = 0; l < 4; ++l)
        if (on & (1 << l)) rec(PairRecord{row[k + l], nbr[k + l], o_nx[l], o_ny[l], o_d[l], o_fn[l], o_ft[l]});
    }
  }
  maxd = hmax(vmaxd);
#endif
  for (; k < ne; ++k) {
    const double d = pair_detail::one_pair<CL>(p, mu, dt, P, F, row[k], nbr[k], kHist ? hist + k : nullptr, rec);
    maxd = vmax(maxd, d);
  }
  return maxd;
}


}  // namespace shearcell
