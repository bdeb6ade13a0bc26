// One pass cut into chunks that OpenMP threads run (numerics.threads).
//
// Why chunks with sums of their own, and not a parallel loop over the table: a disk's force
// is a sum over its contacts, and a floating-point sum's bits depend on its order. Each chunk
// of the half table sums into a force array of its own, and the arrays are added in chunk
// order afterwards, so the bits depend on the number of chunks (the config's
// numerics.threads) and on nothing else: not on which thread runs which chunk, nor on whether
// the kernel was built with OpenMP at all (without it the chunks run in turn on one thread).
// Passes over disks (the step, the unpacking of the sums) work disk by disk and are cut at
// multiples of four, so that each disk takes the same vector or scalar path as in one chunk:
// their bits do not depend on the count at all.
#pragma once
#include <cstddef>

#include "base/flush_subnormals.hpp"

namespace shearcell {

constexpr int kMaxChunks = 64;  // the bound of numerics.threads

// Start of chunk c of `chunks` over [0, n): a multiple of four, and n for c = chunks.
inline std::size_t chunk_begin(std::size_t n, int chunks, int c) {
  if (c >= chunks) return n;
  return (n * static_cast<std::size_t>(c) / static_cast<std::size_t>(chunks)) & ~std::size_t(3);
}

// f(c) for every chunk c in [0, chunks), on up to `chunks` threads. The flush mode is per
// thread (flush_subnormals.hpp), so each chunk sets it: a chunk gives the same bits on a
// worker thread as on the caller's. f must not throw (an exception cannot leave an OpenMP
// region).
template <class F>
void for_chunks(int chunks, F&& f) {
  if (chunks <= 1) {
    f(0);
    return;
  }
#if defined(_OPENMP)
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
#endif
  for (int c = 0; c < chunks; ++c) {
    const FlushSubnormals ftz;
    f(c);
  }
}

}  // namespace shearcell
