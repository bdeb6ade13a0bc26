// numerics.threads: one run on several threads (numerics/chunks.hpp). The bits depend on the
// number of chunks only, so a run on two threads is reproducible and resumable bit for bit,
// and it differs from the one-thread run by rounding alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "files.hpp"
#include "helpers.hpp"
#include "io/config.hpp"
#include "numerics/chunks.hpp"
#include "run/simulation.hpp"
#include "run/transplant.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;

TEST(Threads, ChunksCoverTheRangeAndStartAtMultiplesOfFour) {
  for (std::size_t n : {0u, 1u, 3u, 4u, 5u, 17u, 1000u, 2911u})
    for (int c : {1, 2, 3, 7, kMaxChunks}) {
      EXPECT_EQ(chunk_begin(n, c, 0), 0u);
      EXPECT_EQ(chunk_begin(n, c, c), n);
      for (int k = 0; k < c; ++k) {
        EXPECT_LE(chunk_begin(n, c, k), chunk_begin(n, c, k + 1)) << n << " " << c << " " << k;
        EXPECT_EQ(chunk_begin(n, c, k) % 4, 0u) << n << " " << c << " " << k;
      }
    }
  // Even: two chunks of a long table differ by less than a block of four.
  const std::size_t mid = chunk_begin(1001, 2, 1);
  EXPECT_LE(std::max(mid, 1001 - mid) - std::min(mid, 1001 - mid), 4u);
}

TEST(Threads, TwoThreadsWriteTheSameFileTwice) {
  const TempDir dir("shearcell_threads_twice");
  for (const char* f : {"a.h5", "b.h5"}) {
    Simulation sim(parse_config(spring_cell(2)));
    ASSERT_EQ(sim.run(straight_run(dir / f)), kOk);
  }
  const std::string a = slurp(dir / "a.h5"), b = slurp(dir / "b.h5");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "two runs on two threads differ";
}

TEST(Threads, AnInterruptedTwoThreadRunResumesBitForBit) {
  const TempDir dir("shearcell_threads_resume");
  {
    Simulation sim(parse_config(spring_cell(2)));
    ASSERT_EQ(sim.run(straight_run(dir / "straight.h5")), kOk);
  }
  {
    Simulation sim(parse_config(spring_cell(2)));
    ASSERT_EQ(sim.run(stopped_at(dir / "resumed.h5", sim.schedule().start_of(kShear) + 0.45)), kInterrupted);
  }
  {
    Simulation sim(parse_config(spring_cell(2)));
    ASSERT_EQ(sim.run(resumed(dir / "resumed.h5")), kOk);
  }
  EXPECT_TRUE(slurp(dir / "straight.h5") == slurp(dir / "resumed.h5"));
}

// From the same state, the forces of one and two chunks agree to rounding: a chunk's sum left
// out or counted twice would be off by a whole contact force. (No spring history here: a
// transplanted state starts without it.)
TEST(Threads, TwoThreadsGiveTheOneThreadForcesToRounding) {
  auto cell = [](int threads) {
    nlohmann::json j = spring_cell(threads);
    j["contact"] = {{"tangential_law", "regularized"}};
    j["walls"]["outer"]["radius"] = 0.074;  // phi ~ 0.8: the resume cell itself is a loose gas
    return parse_config(j);
  };
  Simulation src(cell(1));
  src.init();
  src.advance(std::lround((src.schedule().start_of(kShear) + 0.05) / src.world().dt));
  const DiskState state = capture(src);
  Simulation one(cell(1)), two(cell(2));
  transplant(state, one, true);
  transplant(state, two, true);
  const Disks &a = one.world().d, &b = two.world().d;
  double fmax = 0, diff = 0;
  for (std::size_t i = 0; i < a.n; ++i) {
    fmax = std::max(fmax, std::hypot(a.fx[i], a.fy[i]));
    diff = std::max({diff, std::hypot(a.fx[i] - b.fx[i], a.fy[i] - b.fy[i]), std::abs(a.tq[i] - b.tq[i]) / 1e-3});
  }
  ASSERT_GT(one.world().table.pass_j.size(), 200u) << "too few contacts to cut the table";
  ASSERT_GT(fmax, 0.0);
  EXPECT_LT(diff, 1e-12 * fmax) << "largest force difference " << diff << " N of " << fmax << " N";
}

// A recorded step (snapshot, contacts) computes the same forces as an unrecorded one, with
// the chunks run in turn: taking snapshots must not change the trajectory.
TEST(Threads, RecordingStepsDoNotChangeTheTwoThreadTrajectory) {
  Simulation plain(parse_config(spring_cell(2))), recorded(parse_config(spring_cell(2)));
  plain.init();
  recorded.init();
  const long steps = std::lround((plain.schedule().start_of(kShear) + 0.05) / plain.world().dt);
  plain.advance(steps);
  long done = 0;
  while (done < steps) {
    const long batch = std::min(49L, steps - done);
    recorded.advance(batch);
    done += batch;
    if (done < steps) {
      recorded.snapshot();
      ++done;
    }
  }
  ASSERT_GT(recorded.last_record().n_contacts, 0);
  EXPECT_TRUE(plain.world().d.x == recorded.world().d.x);
  EXPECT_TRUE(plain.world().d.vy == recorded.world().d.vy);
}

// The flush mode is per thread: the worker threads must set it too. Four free disks give a
// first chunk of none and a second of all four, so a worker thread steps every disk. They
// start at 1e-300 m/s, below v_reg: the bottom friction's decay (19.6 s-1) would take them
// below the smallest normal number (2.2e-308) within 0.9 s.
TEST(Threads, WorkerThreadsFlushSubnormals) {
  std::vector<Disk> disks = {{0.0, 0.0, 1e-300, 0.0}, {0.05, 0.0, 0.0, -7e-301}, {0.0, 0.05, 3e-301, 4e-301},
                             {0.05, 0.05, -5e-301, 2e-301}};
  nlohmann::json j = particles_config(disks, {{"tangential_law", "regularized"}}, 2.0);
  j["bottom_friction"] = {{"mu", 2e-5}};
  j["numerics"] = {{"threads", 2}};
  // New threads inherit the mode of the thread that makes them, which may be in or out of the
  // stepper: take it away from every thread of the team first.
#if defined(_OPENMP) && defined(SHEARCELL_HAVE_MXCSR)
#pragma omp parallel num_threads(2)
  _mm_setcsr(_mm_getcsr() & ~(FlushSubnormals::kFtz | FlushSubnormals::kDaz));
#endif
  Simulation sim(parse_config(j));
  sim.init();
  ASSERT_EQ(chunk_begin(4, 2, 1), 0u);
  sim.advance(std::lround(2.0 / sim.world().dt));
  const Disks& d = sim.world().d;
  for (const auto* v : {&d.vx, &d.vy, &d.ux, &d.uy, &d.fx, &d.fy})
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NE(std::fpclassify((*v)[i]), FP_SUBNORMAL) << "disk " << i << ": " << (*v)[i];
  EXPECT_LT(std::abs(d.vx[0]), 1e-302) << "the disks should have decayed";
}

TEST(Threads, ACountOutsideOneToSixtyFourIsRefusedNamingTheKey) {
  for (int bad : {0, 65}) {
    try {
      parse_config(spring_cell(bad));
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("numerics.threads"), std::string::npos) << e.what();
    }
  }
}

// The unrecorded step on several threads is one parallel region (run/fused_step.hpp), the
// recorded one runs the chunks in turn through compute_forces: the same sums in the same
// order, so a run that records every step and one that records none end bit for bit alike.
TEST(Threads, TheOneRegionStepIsTheRecordedStep) {
  for (int threads : {2, 3}) {
    Simulation a(parse_config(spring_cell(threads))), b(parse_config(spring_cell(threads)));
    a.init();
    b.init();
    const long n = a.total_steps();  // through compression into the shear, the rings loaded
    a.advance(n);
    // The test means something only if the last chunk's disks touch the rings: counted.
    const std::size_t last = chunk_begin(b.world().d.n, threads, threads - 1);
    long last_chunk_ring_contacts = 0;
    for (long k = 0; k < n; ++k) {
      b.observe();
      for (const ContactRow& r : b.last_record().rows)
        last_chunk_ring_contacts += r.kind != kDisk && static_cast<std::size_t>(r.i) >= last;
    }
    EXPECT_GT(last_chunk_ring_contacts, 0) << threads << " threads";
    const Disks &da = a.world().d, &db = b.world().d;
    ASSERT_EQ(a.world().step, b.world().step);
    EXPECT_GT(a.world().search.builds(), 1);
    for (std::size_t i = 0; i < da.n; ++i) {
      ASSERT_EQ(da.x[i], db.x[i]) << threads << " threads, disk " << i;
      ASSERT_EQ(da.vy[i], db.vy[i]) << threads << " threads, disk " << i;
      ASSERT_EQ(da.w[i], db.w[i]) << threads << " threads, disk " << i;
    }
  }
}
