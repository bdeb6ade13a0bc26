// A whole run: scene, time loop with its event schedule (snapshots, observables,
// checkpoints, progress), and the final H5MD file.
#pragma once
#include <memory>
#include <string>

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
