// The force pass of one step: disk-disk pairs from the half table (pair_pass.hpp), disk-bump
// pairs, disks on the smooth rings, and the bottom friction of Eq. 7. One instantiation per
// contact law L (model/laws/laws.hpp), picked once before the time loop (stepper.cpp), so
// the inner loops carry no per-contact dispatch; REC adds the bookkeeping of recording
// steps. The bottom friction is a branch per pass, outside the loops.
#pragma once
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "model/contact_law.hpp"
#include "numerics/chunks.hpp"
#include "numerics/pair_pass.hpp"
#include "world/world.hpp"

namespace shearcell {

// A contact of disk i with a partner of prescribed motion (a ring's cylinder or one of its
// bumps, id j of kind `kind`): the force goes to the disk alone; on recording steps its
// moment about the axis goes to that ring's torque.
template <class L, bool REC>
inline void ring_contact(PackedForce& f, Recorder* rec, const ContactParams& p, bool inner, std::int32_t i,
                         std::int32_t j, PartnerKind kind, double xi, double yi, double ai, double nx, double ny,
                         double delta, const ContactForce& cf) {
  const double Fx = -cf.fn * nx - cf.ft * ny, Fy = -cf.fn * ny + cf.ft * nx;
  f.fx += Fx;
  f.fy += Fy;
  f.tq += ai * cf.ft;
  if constexpr (REC) {
    const double cx = xi + ai * nx, cy = yi + ai * ny;
    (inner ? rec->torque_inner : rec->torque_outer) += -(cx * Fy - cy * Fx);
    rec->add(i, j, kind, nx, ny, cf.fn, cf.ft, delta, L::Elastic::energy(p, delta));
  } else {
    (void)rec, (void)p, (void)inner, (void)i, (void)j, (void)kind, (void)xi, (void)yi, (void)delta;
  }
}

template <class L, bool REC>
inline double wall_contacts(World& w, Recorder* rec, PackedForce* F, const Ring& ring,
                            const std::vector<std::int32_t>& list, std::vector<double>& hist, PartnerKind kind,
                            double maxd, std::size_t k0, std::size_t k1) {
  constexpr bool kHist = L::has_history;
  Disks& d = w.d;
  const ContactParams& p = w.cfg.contact;
  const double mu = w.cfg.mu_wall, dt = w.dt, R = ring.radius, om = ring.omega, vr = ring.radial_speed;
  const double side = ring.inner ? -1.0 : 1.0;  // normal from the disk to the wall = side * r_hat
  for (std::size_t k = k0; k < k1; ++k) {
    const std::int32_t i = list[k];
    const double x = d.x[i], y = d.y[i], ai = d.radius[i];
    const double r = std::sqrt(x * x + y * y);
    const double delta = ring.inner ? R + ai - r : r + ai - R;
    double dummy = 0;
    double& xi = kHist ? hist[k] : dummy;
    if (delta <= 0) {
      xi = 0;
      continue;
    }
    const double ux = x / r, uy = y / r, nx = side * ux, ny = side * uy;
    const double wx = -om * R * uy + vr * ux, wy = om * R * ux + vr * uy;  // wall surface velocity
    const ContactForce cf = contact_force<L>(p, mu, nx, ny, delta, d.ux[i] - wx, d.uy[i] - wy,
                                                  d.uw[i] * ai, xi, dt);
    ring_contact<L, REC>(F[i], rec, p, ring.inner, i, 0, kind, x, y, ai, nx, ny, delta, cf);
    maxd = std::max(maxd, delta);
  }
  return maxd;
}

// Eq. 7 as a drag coefficient c (force = -c v): mu_b G / |v|, regularised below v_reg and
// capped at m / dt so that friction stops a disk but never reverses it; a disk at rest
// feels nothing.
//
// The coefficient is computed in single precision (IEEE, so still the same bits on every
// machine): its sqrt and divide in double took ~1 ns per disk, a tenth of the step, for a
// force 1e-5 of the contact forces, whose relative error is then 6e-8.
inline double bottom_friction(double vx, double vy, float mug, float m_over_dt, float vreg) {
  const float speed = std::sqrt(static_cast<float>(vx * vx + vy * vy));
  return vmin(mug / vmax(speed, vreg), m_over_dt);
}
#if defined(SHEARCELL_SIMD4)
inline V4 bottom_friction(V4 vx, V4 vy, const float* mug, const float* m_over_dt, float vreg) {
  const __m128 speed = _mm_sqrt_ps(_mm256_cvtpd_ps((vx * vx + vy * vy).v));
  const __m128 c = _mm_min_ps(_mm_div_ps(_mm_loadu_ps(mug), _mm_max_ps(speed, _mm_set1_ps(vreg))), _mm_loadu_ps(m_over_dt));
  return _mm256_cvtps_pd(c);
}
#endif

// Sums F into the arrays the integrators read (zeroing F), adding the bottom friction if BF,
// for the disks [i0, n) with i0 a multiple of four.
template <bool BF>
inline void unpack_forces(World& w, PackedForce* __restrict F, std::size_t i0, std::size_t n) {
  Disks& d = w.d;
  double* __restrict fx = d.fx.data();
  double* __restrict fy = d.fy.data();
  double* __restrict tq = d.tq.data();
  const double* __restrict vx = d.ux.data();
  const double* __restrict vy = d.uy.data();
  const float vreg = static_cast<float>(w.cfg.v_reg);
  const float* __restrict mug = w.mu_g.data();
  const float* __restrict mdt = w.m_over_dt.data();
  std::size_t i = i0;
#if defined(SHEARCELL_SIMD4)
  for (; i + 4 <= n; i += 4) {
    __m256d gx, gy, gt, pad;
    pair_detail::transpose4(_mm256_load_pd(&F[i].fx), _mm256_load_pd(&F[i + 1].fx), _mm256_load_pd(&F[i + 2].fx),
                            _mm256_load_pd(&F[i + 3].fx), gx, gy, gt, pad);
    const __m256d zero = _mm256_setzero_pd();
    for (int l = 0; l < 4; ++l) _mm256_store_pd(&F[i + l].fx, zero);
    V4 Gx = gx, Gy = gy;
    if constexpr (BF) {
      const V4 ux = _mm256_loadu_pd(vx + i), uy = _mm256_loadu_pd(vy + i);
      const V4 c = bottom_friction(ux, uy, mug + i, mdt + i, vreg);
      Gx = Gx - c * ux;
      Gy = Gy - c * uy;
    }
    _mm256_storeu_pd(fx + i, Gx.v);
    _mm256_storeu_pd(fy + i, Gy.v);
    _mm256_storeu_pd(tq + i, gt);
  }
#endif
  for (; i < n; ++i) {
    double gx = F[i].fx, gy = F[i].fy;
    if constexpr (BF) {
      const double c = bottom_friction(vx[i], vy[i], mug[i], mdt[i], vreg);
      gx = gx - c * vx[i];
      gy = gy - c * vy[i];
    }
    fx[i] = gx;
    fy[i] = gy;
    tq[i] = F[i].tq;
    F[i] = {0.0, 0.0, 0.0, 0.0};
  }
}

// Adds the sums of chunks 1 .. chunks - 1 into chunk 0's, disk by disk in chunk order,
// zeroing them, for the disks [i0, i1).
inline void merge_chunk_sums(PairScratch& s, std::size_t i0, std::size_t i1) {
  PackedForce* __restrict F = s.sums(0);
  for (int c = 1; c < s.chunks; ++c) {
    PackedForce* __restrict G = s.sums(c);
    for (std::size_t i = i0; i < i1; ++i) {
      F[i].fx = F[i].fx + G[i].fx;
      F[i].fy = F[i].fy + G[i].fy;
      F[i].tq = F[i].tq + G[i].tq;
      G[i] = {0.0, 0.0, 0.0, 0.0};
    }
  }
}

// The sums to the integrators' arrays: in one pass, or split by disk over the chunks' threads.
// Chunk c of the disks: the other chunks' sums merged into chunk 0's, then to the integrators'
// arrays.
template <bool BF>
inline void unpack_chunk(World& w, int c) {
  PairScratch& s = w.pairs;
  const std::size_t n = w.d.n;
  const std::size_t i0 = chunk_begin(n, s.chunks, c), i1 = chunk_begin(n, s.chunks, c + 1);
  merge_chunk_sums(s, i0, i1);
  unpack_forces<BF>(w, s.sums(0), i0, i1);
}

// The sums to the integrators' arrays: in one pass, or split by disk over the chunks' threads.
template <bool BF>
inline void unpack_all(World& w) {
  for_chunks(w.pairs.chunks, [&](int c) { unpack_chunk<BF>(w, c); });
}

// Chunk c of the disk-disk pass over the half table into its own sums; its largest overlap.
template <class L, class Rec>
double pair_chunk(World& w, const ContactParams& p, double mu, double dt, int c, Rec&& rec) {
  constexpr bool kHist = L::has_history;
  NeighborTable& t = w.table;
  PairScratch& s = w.pairs;
  const std::size_t ne = t.pass_j.size(), k0 = chunk_begin(ne, s.chunks, c), k1 = chunk_begin(ne, s.chunks, c + 1);
  return pair_pass<L>(p, mu, dt, s.disk.data(), s.sums(c), t.pass_i.data() + k0, t.pass_j.data() + k0,
                      kHist ? t.pass_hist.data() + k0 : nullptr, k1 - k0, rec);
}

// The disk-disk pass: one chunk, or one per chunk with a sum of its own (numerics/chunks.hpp).
// A recording step runs the chunks in turn on this thread, so that its contacts come in entry
// order and its forces have the same bits as an unrecorded step's.
template <class L, class Rec>
double pair_chunks(World& w, const ContactParams& p, double mu, double dt, Rec&& rec) {
  const int C = w.pairs.chunks;
  double maxd[kMaxChunks] = {};
  if constexpr (std::is_same_v<std::decay_t<Rec>, NoRecord>)
    for_chunks(C, [&](int c) { maxd[c] = pair_chunk<L>(w, p, mu, dt, c, NoRecord{}); });
  else
    for (int c = 0; c < C; ++c) maxd[c] = pair_chunk<L>(w, p, mu, dt, c, rec);
  double m = maxd[0];
  for (int c = 1; c < C; ++c) m = std::max(m, maxd[c]);
  return m;
}

// The entries of a list sorted by disk that belong to the disks [i0, i1).
inline std::pair<std::size_t, std::size_t> disk_span(const std::vector<std::int32_t>& sorted, std::size_t i0,
                                                     std::size_t i1) {
  const auto b = std::lower_bound(sorted.begin(), sorted.end(), static_cast<std::int32_t>(i0));
  const auto e = std::lower_bound(b, sorted.end(), static_cast<std::int32_t>(i1));
  return {static_cast<std::size_t>(b - sorted.begin()), static_cast<std::size_t>(e - sorted.begin())};
}

// The contacts with the rings of the disks [i0, i1): disk-bump pairs from the table and disks
// on the smooth rings, summed into F after that chunk's disk-disk pairs; returns the largest
// overlap. On several threads each chunk of disks sums its own into its chunk's array, so that
// a thread reads and writes the disks it advances (the ring's disks lie all round the cell).
template <class L, bool REC>
double ring_pass(World& w, Recorder* rec, PackedForce* __restrict F, std::size_t i0, std::size_t i1) {
  constexpr bool kHist = L::has_history;
  const Disks& d = w.d;
  const Bumps& b = w.b;
  NeighborTable& t = w.table;
  const ContactParams p = w.cfg.contact;  // by value: the force stores cannot alias it
  const double mub = w.cfg.mu_bump, dt = w.dt;
  const double* __restrict x = d.x.data();
  const double* __restrict y = d.y.data();
  const double* __restrict vx = d.ux.data();
  const double* __restrict vy = d.uy.data();
  const double* __restrict om = d.uw.data();
  const double* __restrict rad = d.radius.data();
  double maxd = 0;
  // Disk-bump entries are few (~0.1 per disk) and mostly touching: a plain branchy loop.
  double dummy = 0;
  const auto [b0, b1] = disk_span(t.brow, i0, i1);
  for (std::size_t k = b0; k < b1; ++k) {
    const std::int32_t i = t.brow[k], j = t.bnbr[k];
    const double xi = x[i], yi = y[i], ai = rad[i];
    const double dx = b.x[j] - xi, dy = b.y[j] - yi, aj = b.radius[j], sum = ai + aj;
    const double r2 = dx * dx + dy * dy;
    double& h = kHist ? t.bhist[k] : dummy;
    if (r2 >= sum * sum) {
      if constexpr (kHist) h = 0;
      continue;
    }
    const double dist = std::sqrt(r2), inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, delta = sum - dist;
    const ContactForce cf = contact_force<L>(p, mub, nx, ny, delta, vx[i] - b.vx[j], vy[i] - b.vy[j],
                                                  om[i] * ai + b.w[j] * aj, h, dt);
    const bool inner = static_cast<std::size_t>(j) < b.n_inner;
    const std::int32_t id = inner ? j : j - static_cast<std::int32_t>(b.n_inner);  // per-ring bump id
    ring_contact<L, REC>(F[i], rec, p, inner, i, id, inner ? kInnerBump : kOuterBump, xi, yi, ai, nx, ny, delta, cf);
    maxd = std::max(maxd, delta);
  }
  if (w.cfg.walls_enabled) {
    const auto [n0, n1] = disk_span(t.win, i0, i1);
    maxd = wall_contacts<L, REC>(w, rec, F, w.inner, t.win, t.win_hist, kInnerWall, maxd, n0, n1);
    const auto [o0, o1] = disk_span(t.wout, i0, i1);
    maxd = wall_contacts<L, REC>(w, rec, F, w.outer, t.wout, t.wout_hist, kOuterWall, maxd, o0, o1);
  }
  return maxd;
}

// Every chunk's ring contacts, in chunk order; the largest overlap.
template <class L, bool REC>
double ring_chunks(World& w, Recorder* rec) {
  PairScratch& s = w.pairs;
  const std::size_t n = w.d.n;
  double maxd = 0;
  for (int c = 0; c < s.chunks; ++c)
    maxd = std::max(maxd, ring_pass<L, REC>(w, rec, s.sums(c), chunk_begin(n, s.chunks, c), chunk_begin(n, s.chunks, c + 1)));
  return maxd;
}

template <class L, bool REC>
void compute_forces(World& w, Recorder* rec) {
  const ContactParams p = w.cfg.contact;
  const double mu = w.cfg.mu_disk, dt = w.dt;
  if (!w.pairs.disk_valid) w.pairs.pack(w.d);
  w.pairs.disk_valid = false;  // the disks move before the next pass
  double maxd;
  if constexpr (REC) {
    maxd = pair_chunks<L>(w, p, mu, dt, [&](const PairRecord& c) {
      rec->add(c.i, c.j, kDisk, c.nx, c.ny, c.fn, c.ft, c.delta, L::Elastic::energy(p, c.delta));
    });
  } else {
    maxd = pair_chunks<L>(w, p, mu, dt, NoRecord{});
  }
  maxd = std::max(maxd, 0.0);
  w.max_delta = std::max(maxd, ring_chunks<L, REC>(w, rec));
  // Back to the arrays the integrators read, adding the bottom friction on the way.
  if (w.cfg.mu_bottom > 0) unpack_all<true>(w);
  else unpack_all<false>(w);
}

}  // namespace shearcell
