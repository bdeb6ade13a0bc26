// Checkpoints (docs/data-format.md section 4): OUT.h5.ckpt holds the state of the time loop
// (rewritten atomically at each checkpoint), OUT.h5.ckpt.data the snapshots and observables
// recorded so far (append-only, one record per checkpoint). A checkpoint is trusted only when
// it proves itself, each check made before anything is allocated from what it guards:
//   state file: magic, format version, byte order, the SHA-256 of its header, the kernel
//   revision and the config hash (else ConfigError: another run's checkpoint), the payload
//   length against the file's, the payload's SHA-256, then every count against the run's
//   shape (disks, bumps, history or not, integrator state) and every index in range;
//   data file: its length and SHA-256 up to the length the state names, then each record's
//   counts against the disk count and the totals the state names.
// A damaged checkpoint throws DamagedFile naming the file and the check that failed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/output.hpp"
#include "io/sha256.hpp"
#include "world/world.hpp"

namespace shearcell {

// How much of the output buffers the data file holds, its length and its running SHA-256.
struct CheckpointCursor {
  std::size_t flushed_snaps = 0, flushed_obs = 0;
  std::uint64_t data_len = 0;
  Sha256 data_hash;
};

// What a checkpoint of this run must look like.
struct CheckpointShape {
  std::size_t disks = 0, bumps = 0;
  bool history = false;   // spring history in the table
  bool contacts = false;  // contacts recorded with the snapshots
  std::size_t integrator_state = 0;
  long max_step = 0;
  std::size_t max_snaps = 0, max_obs = 0;
  Sha256::Digest config_hash{};
  std::string revision;
};

CheckpointShape checkpoint_shape(const World& w, std::size_t integrator_state, long max_step,
                                 std::size_t max_snaps, std::size_t max_obs, const std::string& revision);

// Everything a checkpoint restores, parsed and checked.
struct CheckpointImage {
  long step = 0;
  std::vector<double> x, y, vx, vy, w, ux, uy, uw, fx, fy, tq;
  double ring[2][4] = {};  // radius, radial_speed, angle, omega of the inner and outer ring
  std::vector<double> bx, by, bvx, bvy, bw;
  NeighborTable table;
  NeighborSearch::Bookkeeping bookkeeping{};
  std::vector<double> integrator;
  OutputBuffers out;  // what the data file holds, plus initial and compressed positions
  std::size_t snaps = 0, obs = 0;
  std::uint64_t data_len = 0;
};

// Appends the records not yet in the data file, then rewrites the state file (temp file,
// fsync, rename, fsync of the directory). Throws IoError naming the file and the OS reason;
// the previous checkpoint stays valid when it does.
void write_checkpoint(const std::string& out, const World& w, const OutputBuffers& buf,
                      const std::vector<double>& integrator_state, const Sha256::Digest& config_hash,
                      const std::string& revision, CheckpointCursor& cur);

// Parses a checkpoint held in memory: state = the state file, data = the data file's first
// bytes (at least the length the state names). check_digests = false only for the fuzzer
// (which cannot forge a SHA-256); every structural check still runs.
CheckpointImage parse_checkpoint(const std::string& state_name, const std::string& state, const std::string& data_name,
                                 const std::string& data, const CheckpointShape& shape, bool check_digests = true);

// Moves a parsed checkpoint into w and buf (appending to buf's records) and sets cur's counts
// and data length (not its hash); returns the integrator state.
std::vector<double> apply_checkpoint(CheckpointImage&& im, World& w, OutputBuffers& buf, CheckpointCursor& cur);

// Reads, checks and applies the checkpoint of `out` to w; returns the integrator state.
// ConfigError when there is none or it belongs to another config or kernel; DamagedFile when
// it fails a check. w and buf are changed only when every check has passed. The data file is
// cut back to the length the state names (a checkpoint interrupted between its two writes).
std::vector<double> read_checkpoint(const std::string& out, const CheckpointShape& shape, World& w,
                                    OutputBuffers& buf, CheckpointCursor& cur);

// "" when path (a state file) and its data file pass every check that needs no config: header,
// payload and data digests. For `shearcell verify`.
std::string check_checkpoint_digests(const std::string& state_path);

// Whether the first bytes of a file are a checkpoint state file's magic.
bool looks_like_checkpoint(const std::string& path);

void remove_checkpoint(const std::string& out);

}  // namespace shearcell
