// One step of a run on several threads (numerics.threads > 1) in one parallel region: the
// disk-disk pass by chunks of the half table and the ring contacts of each chunk of disks,
// then, past one barrier, the sums unpacked and the disks advanced by chunks of disks.
//
// Why: a step of the reference cell is ~30 us, and three fork-joins per step (pair pass,
// unpacking, integration) with the ring contacts serial between them cost as much as the
// second thread saved. The arithmetic is that of compute_forces and the integrator's advance
// in the same order (into each chunk's sums its pairs, then its disks' ring contacts; the
// chunks merged in order), so the bits are those of a recorded step: they depend on the chunk
// count alone (numerics/chunks.hpp). The search, the ring motion and the checks stay outside.
#pragma once
#include <algorithm>

#include "numerics/chunks.hpp"
#include "numerics/integrators.hpp"
#include "run/forces.hpp"

namespace shearcell {

// The largest overlap as compute_forces finds it: the chunks' pairs in order, at least 0, then
// the chunks' rings in order (the same order, so that a NaN is treated alike).
inline double largest(const double* maxd, const double* ring, int chunks) {
  double m = maxd[0];
  for (int c = 1; c < chunks; ++c) m = std::max(m, maxd[c]);
  double r = 0;
  for (int c = 0; c < chunks; ++c) r = std::max(r, ring[c]);
  return std::max(std::max(m, 0.0), r);
}

// Forces and the advance of one unrecorded step; false (and the disks not advanced) when an
// overlap exceeds `bound`, with the forces unpacked as compute_forces leaves them.
template <class L, bool BF>
bool fused_step(World& w, Integrator& integ, Motion m, double bound) {
  PairScratch& s = w.pairs;
  const ContactParams p = w.cfg.contact;
  const double mu = w.cfg.mu_disk, dt = w.dt;
  if (!s.disk_valid) s.pack(w.d);
  s.disk_valid = false;
  const std::size_t n = w.d.n;
  const int C = s.chunks;
  double maxd[kMaxChunks] = {}, ring[kMaxChunks] = {};  // each chunk's largest overlap: pairs, rings
  double vmax2[kMaxChunks] = {};
#if defined(_OPENMP)
#pragma omp parallel num_threads(C)
#endif
  {
    const FlushSubnormals ftz;
#if defined(_OPENMP)
#pragma omp for schedule(static, 1)
#endif
    for (int c = 0; c < C; ++c) {
      maxd[c] = pair_chunk<L>(w, p, mu, dt, c, NoRecord{});
      ring[c] = ring_pass<L, false>(w, nullptr, s.sums(c), chunk_begin(n, C, c), chunk_begin(n, C, c + 1));
    }
    // (the implicit barrier of the loop above: every sum is complete)
    const double worst = largest(maxd, ring, C);
#if defined(_OPENMP)
#pragma omp for schedule(static, 1) nowait  // the region's end is the barrier
#endif
    for (int c = 0; c < C; ++c) {
      unpack_chunk<BF>(w, c);
      if (!(worst > bound)) vmax2[c] = integ.advance_chunk(m, chunk_begin(n, C, c), chunk_begin(n, C, c + 1));
    }
  }
  w.max_delta = largest(maxd, ring, C);
  if (w.max_delta > bound) return false;
  double v = vmax2[0];
  for (int c = 1; c < C; ++c) v = vmax(v, vmax2[c]);
  integ.finish_advance(m, v);
  return true;
}

}  // namespace shearcell
