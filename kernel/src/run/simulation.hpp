// A whole run: scene, time loop with its events (snapshots, observables, checkpoints,
// progress), and the final H5MD file. run() plans the events, starts or resumes, steps to the
// end of the schedule and writes the result.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/output.hpp"
#include "world/scene.hpp"
#include "run/stepper.hpp"
#include "world/world.hpp"

namespace shearcell {

struct RunOptions {
  std::string out_path;
  bool resume = false;
  double stop_at = -1;  // simulated time at which to act as if interrupted (tests)
  bool progress = true;
  // With resume: a missing, foreign or damaged checkpoint is reported and the run starts
  // afresh instead of failing (the workflow's mode).
  bool or_start = false;
};

// Exit codes of the shearcell binary (README.md, docs/faults.md).
enum ExitCode {
  kOk = 0,
  kInternal = 1,     // a bug
  kBadInput = 2,     // invalid config or command line; a checkpoint of another config
  kUnstable = 3,     // NaN/inf, an overlap or a displacement beyond its bound
  kDamaged = 4,      // verify: a file fails its check; --resume: a damaged checkpoint
  kWriteFailed = 5,  // writing a result or checkpoint failed (disk full, permissions)
  kInterrupted = 130
};

class Simulation {
 public:
  explicit Simulation(Config c);
  // Runs to the end (or to an interruption); returns the exit code. Throws UnstableError.
  int run(const RunOptions& o);

  // For the benchmark: step without recording.
  void init();
  void advance(long steps);
  // For the benchmark's floor: the same steps without their checks; returns the seconds the
  // neighbour search took in them (Stepper::floor_steps).
  double advance_floor(long steps);
  // One recorded step; returns the observables of its instant (tests, diagnostics).
  ObservableRow observe();
  // For the benchmark: one recorded step that takes a snapshot, as the time loop does
  // (positions, velocities, spins; contacts when the config writes them).
  void snapshot() { record(true, false); }
  const Recorder& last_record() const { return rec_; }
  World& world() { return w_; }
  const Schedule& schedule() const { return s_; }
  long total_steps() const;

 private:
  // The steps at which the time loop acts, from the schedule, the config and the options.
  struct Events {
    long end = 0;         // the last step
    long measured = 0;    // the first step of the schedule's measured phase
    long obs_every = 1, ckpt_every = 1;
    long stop = -1;       // RunOptions::stop_at as a step, or -1
    std::vector<long> snaps;
  };
  // Where the time loop stands: the next snapshot to take, and the wall clock for progress.
  struct Loop {
    std::size_t next_snap = 0;
    long step0 = 0;
    std::chrono::steady_clock::time_point wall0;
  };
  Events plan_events(const RunOptions& o) const;
  // From the checkpoint (with o.resume), else from the scene as built; positions the loop.
  Loop start_or_resume(const RunOptions& o, const Events& e);
  // Steps to e.end; false when interrupted (the checkpoint written).
  bool time_loop(const RunOptions& o, const Events& e, Loop& l);
  // The last snapshot, the checks of what was recorded, the result file.
  void finish(const RunOptions& o, const Events& e, Loop& l);
  void progress_line(const Events& e, const Loop& l) const;
  void record(bool snapshot, bool observable);
  void write_checkpoint(const std::string& out);
  void read_checkpoint(const std::string& out, const CheckpointShape& shape);

  World w_;
  Schedule s_;
  std::unique_ptr<Stepper> stepper_;
  OutputBuffers out_;
  Recorder rec_;
  CheckpointCursor ckpt_;  // how much of out_ the checkpoint's data file holds (io/checkpoint.hpp)
  Sha256::Digest config_hash_{};
};

std::string git_revision();

}  // namespace shearcell
