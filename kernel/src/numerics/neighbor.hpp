// Neighbour search: a cell grid and a Verlet table with skin. Disk pairs are stored once
// (half table, i < j, CSR by i); disk-bump pairs and the disks near each smooth ring in
// lists of their own, so the force loops need no type test per contact. The table is
// rebuilt only when the displacement bound since the last build exceeds the skin.
// Tangential-spring history lives beside each entry and is carried over on rebuild;
// it is allocated only when the contact law keeps history.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "model/state.hpp"
#include "model/walls.hpp"

namespace shearcell {

struct NeighborTable {
  // Disk-disk half table.
  // row[k] is the i of entry k, so the pass list (below) is selected in one flat loop.
  std::vector<std::int32_t> start, row, nbr;
  std::vector<double> hist;
  // Disk-bump table (CSR by disk).
  std::vector<std::int32_t> bstart, brow, bnbr;
  std::vector<double> bhist;
  // Disks near the smooth inner / outer cylinder.
  std::vector<std::int32_t> win, wout;
  std::vector<double> win_hist, wout_hist;

  // The entries (i, j) the force pass evaluates (pair_pass.hpp): those of the
  // half table within the near skin, a subset refreshed far more often than the table is
  // rebuilt. With spring history, pass_k is each one's table entry and pass_hist its
  // elongation while it is in the list (hist holds it otherwise).
  std::vector<std::int32_t> pass_i, pass_j, pass_k;
  std::vector<double> pass_hist;

  // Writes the pass list's spring elongations back to the table's.
  void store_pass_history() {
    for (std::size_t m = 0; m < pass_k.size(); ++m) hist[pass_k[m]] = pass_hist[m];
  }

  // row and brow follow from start and bstart (called after a build or a restore).
  void derive_rows() {
    auto fill = [](const std::vector<std::int32_t>& st, std::vector<std::int32_t>& r) {
      r.resize(st.empty() ? 0 : static_cast<std::size_t>(st.back()));
      for (std::size_t i = 0; i + 1 < st.size(); ++i)
        for (std::int32_t k = st[i]; k < st[i + 1]; ++k) r[k] = static_cast<std::int32_t>(i);
    };
    fill(start, row);
    fill(bstart, brow);
  }
};

class NeighborSearch {
 public:
  NeighborSearch() = default;
  // extent: half side of the square holding every particle; rmax: largest radius.
  void setup(std::size_t n_disks, std::size_t n_bumps, double extent, double rmax, double skin,
             double near_skin, bool keep_history, bool walls);

  // Rebuilds `table` for the current positions, carrying spring history over.
  void build(const Disks& d, const Bumps& b, const Ring& in, const Ring& out, NeighborTable& table);

  // Refreshes table.pass_* from the table for the current positions.
  void compact(const Disks& d, NeighborTable& table) { select(d, table, true); }

  // Displacement bookkeeping, fed by the integrator (largest speed of the step) and the rings.
  void add_disk_motion(double distance) {
    disk_disp_ += distance;
    near_disp_ += distance;
    max_step_ = std::max(max_step_, distance);
  }
  // The largest distance a disk has moved in one step (the stepper's tunnelling check).
  double max_step_motion() const { return max_step_; }
  bool needs_rebuild(const Ring& in, const Ring& out) const;
  bool needs_compaction() const { return uses_near_ && 2 * near_disp_ > near_skin_; }

  double skin() const { return skin_; }
  long builds() const { return builds_; }
  // State that a checkpoint must carry for an exact resume.
  struct Bookkeeping {
    double disk_disp, near_disp, in_angle, in_radius, out_angle, out_radius;
    long builds, compactions;
  };
  long compactions() const { return compactions_; }
  Bookkeeping bookkeeping() const;
  void restore(const Bookkeeping& b);
  // Capacity so that rebuilds inside the time loop do not allocate.
  void reserve(NeighborTable& t) const;

 private:
  void bin(const std::vector<double>& x, const std::vector<double>& y, std::size_t n,
           std::vector<std::int32_t>& cstart, std::vector<std::int32_t>& items);
  int cell_of(double x, double y) const;
  // compact(); `sync`: first store the current list's spring history in the table.
  void select(const Disks& d, NeighborTable& table, bool sync);
  void remember_rings(const Ring& in, const Ring& out);

  std::size_t n_disks_ = 0, n_bumps_ = 0;
  double origin_ = 0, cell_ = 1, skin_ = 0, near_skin_ = 0;
  bool uses_near_ = false;
  int nc_ = 1;
  bool keep_history_ = false, walls_ = false;
  std::vector<std::int32_t> cstart_, citems_, bcstart_, bcitems_, tmp_cell_;
  NeighborTable old_;
  double disk_disp_ = 0, near_disp_ = 0, max_step_ = 0;
  double in_angle_ = 0, in_radius_ = 0, out_angle_ = 0, out_radius_ = 0;
  long builds_ = 0, compactions_ = 0;
};

}  // namespace shearcell
