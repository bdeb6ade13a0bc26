#include "numerics/neighbor.hpp"

#include <algorithm>
#include <cmath>

namespace shearcell {

void NeighborSearch::setup(std::size_t n_disks, std::size_t n_bumps, double extent, double rmax,
                           double skin, double near_skin, bool keep_history, bool walls) {
  n_disks_ = n_disks;
  n_bumps_ = n_bumps;
  skin_ = skin;
  near_skin_ = near_skin;
  uses_near_ = near_skin < skin;  // a near list only pays when it is thinner than the table
  keep_history_ = keep_history;
  walls_ = walls;
  cell_ = 2 * rmax + skin;
  origin_ = -extent;
  nc_ = std::max(1, static_cast<int>(std::ceil(2 * extent / cell_)));
  cstart_.assign(static_cast<std::size_t>(nc_) * nc_ + 1, 0);
  bcstart_.assign(cstart_.size(), 0);
  citems_.assign(n_disks, 0);
  bcitems_.assign(n_bumps, 0);
  tmp_cell_.assign(std::max(n_disks, n_bumps), 0);
  reserve(old_);
}

void NeighborSearch::reserve(NeighborTable& t) const {
  // A disk touches at most ~7 disks and ~3 bumps within the skin; the factors leave room
  // for dense transients.
  const std::size_t n = n_disks_;
  t.start.reserve(n + 1);
  t.nbr.reserve(12 * n + 64);
  t.row.reserve(12 * n + 64);
  t.pass_i.reserve(12 * n + 64);
  t.pass_j.reserve(12 * n + 64);
  if (keep_history_) {
    t.pass_k.reserve(12 * n + 64);
    t.pass_hist.reserve(12 * n + 64);
  }
  t.bstart.reserve(n + 1);
  t.bnbr.reserve(6 * n + 64);
  t.brow.reserve(6 * n + 64);
  t.win.reserve(n);
  t.wout.reserve(n);
  if (keep_history_) {
    t.hist.reserve(12 * n + 64);
    t.bhist.reserve(6 * n + 64);
    t.win_hist.reserve(n);
    t.wout_hist.reserve(n);
  }
}

int NeighborSearch::cell_of(double x, double y) const {
  // Clamped, so a disk that escaped the cell still has a (wrong but safe) cell; clamped
  // before the conversion, which is undefined for NaN and for values beyond int (an unstable
  // run rebuilds its table before the stepper stops it).
  auto index = [this](double u) {
    const double f = (u - origin_) / cell_;
    return f > 0 ? (f < nc_ - 1 ? static_cast<int>(f) : nc_ - 1) : 0;
  };
  return index(y) * nc_ + index(x);
}

void NeighborSearch::bin(const std::vector<double>& x, const std::vector<double>& y, std::size_t n,
                         std::vector<std::int32_t>& cstart, std::vector<std::int32_t>& items) {
  std::fill(cstart.begin(), cstart.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    tmp_cell_[i] = cell_of(x[i], y[i]);
    ++cstart[tmp_cell_[i] + 1];
  }
  for (std::size_t c = 1; c < cstart.size(); ++c) cstart[c] += cstart[c - 1];
  // Fill in index order inside each cell, using the end pointer as cursor.
  for (std::size_t i = 0; i < n; ++i) items[cstart[tmp_cell_[i]]++] = static_cast<std::int32_t>(i);
  for (std::size_t c = cstart.size() - 1; c > 0; --c) cstart[c] = cstart[c - 1];
  cstart[0] = 0;
}

void NeighborSearch::remember_rings(const Ring& in, const Ring& out) {
  in_angle_ = in.angle;
  in_radius_ = in.radius;
  out_angle_ = out.angle;
  out_radius_ = out.radius;
}

bool NeighborSearch::needs_rebuild(const Ring& in, const Ring& out) const {
  const double ring = std::max(
      std::abs(in.angle - in_angle_) * (in.radius + in.bump_radius) + std::abs(in.radius - in_radius_),
      std::abs(out.angle - out_angle_) * (out.radius + out.bump_radius) + std::abs(out.radius - out_radius_));
  // Two disks approach by at most 2 disk_disp_, a disk and a wall by disk_disp_ + ring.
  return 2 * disk_disp_ > skin_ || disk_disp_ + ring > skin_;
}

NeighborSearch::Bookkeeping NeighborSearch::bookkeeping() const {
  return {disk_disp_, near_disp_, in_angle_, in_radius_, out_angle_, out_radius_, builds_, compactions_};
}

void NeighborSearch::restore(const Bookkeeping& b) {
  disk_disp_ = b.disk_disp;
  near_disp_ = b.near_disp;
  compactions_ = b.compactions;
  in_angle_ = b.in_angle;
  in_radius_ = b.in_radius;
  out_angle_ = b.out_angle;
  out_radius_ = b.out_radius;
  builds_ = b.builds;
}

namespace {
// Looks up the history of pair (key) in the old list segment [lo, hi).
inline double carry(const std::vector<std::int32_t>& keys, const std::vector<double>& hist,
                    std::int32_t lo, std::int32_t hi, std::int32_t key) {
  for (std::int32_t k = lo; k < hi; ++k)
    if (keys[k] == key) return hist[k];
  return 0.0;
}
}  // namespace

void NeighborSearch::build(const Disks& d, const Bumps& b, const Ring& in, const Ring& out,
                           NeighborTable& t) {
  if (keep_history_) {
    t.store_pass_history();  // the carry below reads the table's history
    std::swap(old_, t);
    t.pass_k.clear();  // stale (two builds old): nothing to store back
    t.pass_hist.clear();
  }
  t.start.clear();
  t.nbr.clear();
  t.hist.clear();
  t.bstart.clear();
  t.bnbr.clear();
  t.bhist.clear();
  t.win.clear();
  t.wout.clear();
  t.win_hist.clear();
  t.wout_hist.clear();

  bin(d.x, d.y, d.n, cstart_, citems_);
  if (n_bumps_ > 0) bin(b.x, b.y, b.n, bcstart_, bcitems_);
  const double s = skin_;
  std::size_t wi = 0, wo = 0;  // cursors into the old wall lists (both sorted by disk)
  for (std::size_t i = 0; i < d.n; ++i) {
    const double xi = d.x[i], yi = d.y[i], ai = d.radius[i];
    const int c = cell_of(xi, yi), cx = c % nc_, cy = c / nc_;
    const auto seg = static_cast<std::int32_t>(t.nbr.size());
    t.start.push_back(seg);
    t.bstart.push_back(static_cast<std::int32_t>(t.bnbr.size()));
    for (int oy = std::max(0, cy - 1); oy <= std::min(nc_ - 1, cy + 1); ++oy)
      for (int ox = std::max(0, cx - 1); ox <= std::min(nc_ - 1, cx + 1); ++ox) {
        const int cc = oy * nc_ + ox;
        for (std::int32_t k = cstart_[cc]; k < cstart_[cc + 1]; ++k) {
          const std::int32_t j = citems_[k];
          if (j <= static_cast<std::int32_t>(i)) continue;
          const double dx = d.x[j] - xi, dy = d.y[j] - yi, cut = ai + d.radius[j] + s;
          if (dx * dx + dy * dy < cut * cut) t.nbr.push_back(j);
        }
        if (n_bumps_ == 0) continue;
        for (std::int32_t k = bcstart_[cc]; k < bcstart_[cc + 1]; ++k) {
          const std::int32_t j = bcitems_[k];
          const double dx = b.x[j] - xi, dy = b.y[j] - yi, cut = ai + b.radius[j] + s;
          if (dx * dx + dy * dy < cut * cut) t.bnbr.push_back(j);
        }
      }
    // Ascending partner order keeps the summation order independent of the cell layout.
    std::sort(t.nbr.begin() + seg, t.nbr.end());
    std::sort(t.bnbr.begin() + t.bstart.back(), t.bnbr.end());
    if (walls_) {
      const double r = std::sqrt(xi * xi + yi * yi);
      if (r - ai < in.radius + s) t.win.push_back(static_cast<std::int32_t>(i));
      if (r + ai > out.radius - s) t.wout.push_back(static_cast<std::int32_t>(i));
    }
    if (keep_history_) {
      const auto ii = static_cast<std::size_t>(i);
      const bool had = ii + 1 < old_.start.size();
      for (std::size_t k = seg; k < t.nbr.size(); ++k)
        t.hist.push_back(had ? carry(old_.nbr, old_.hist, old_.start[ii], old_.start[ii + 1], t.nbr[k]) : 0.0);
      for (std::size_t k = t.bstart.back(); k < t.bnbr.size(); ++k)
        t.bhist.push_back(had ? carry(old_.bnbr, old_.bhist, old_.bstart[ii], old_.bstart[ii + 1], t.bnbr[k]) : 0.0);
      if (walls_) {
        auto wall = [&](const std::vector<std::int32_t>& nw, std::vector<double>& nh,
                        const std::vector<std::int32_t>& ow, const std::vector<double>& oh, std::size_t& cur) {
          while (cur < ow.size() && ow[cur] < static_cast<std::int32_t>(i)) ++cur;
          if (!nw.empty() && nw.back() == static_cast<std::int32_t>(i) && nh.size() < nw.size())
            nh.push_back(cur < ow.size() && ow[cur] == static_cast<std::int32_t>(i) ? oh[cur] : 0.0);
        };
        wall(t.win, t.win_hist, old_.win, old_.win_hist, wi);
        wall(t.wout, t.wout_hist, old_.wout, old_.wout_hist, wo);
      }
    }
  }
  t.start.push_back(static_cast<std::int32_t>(t.nbr.size()));
  t.bstart.push_back(static_cast<std::int32_t>(t.bnbr.size()));
  t.derive_rows();
  disk_disp_ = 0;
  remember_rings(in, out);
  ++builds_;
  select(d, t, false);
}

void NeighborSearch::select(const Disks& d, NeighborTable& t, bool sync) {
  near_disp_ = 0;
  if (keep_history_ && sync) t.store_pass_history();
  const std::size_t ne = t.nbr.size();
  t.pass_i.resize(ne);  // within the reserved capacity; trimmed below
  t.pass_j.resize(ne);
  if (keep_history_) t.pass_k.resize(ne);
  const double* x = d.x.data();
  const double* y = d.y.data();
  const double* a = d.radius.data();
  std::int32_t* out_i = t.pass_i.data();
  std::int32_t* out_j = t.pass_j.data();
  const double s = uses_near_ ? near_skin_ : INFINITY;
  std::size_t m = 0;
  for (std::size_t k = 0; k < ne; ++k) {  // write every entry, keep the near ones: no branch
    const std::int32_t i = t.row[k], j = t.nbr[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i], cut = a[i] + a[j] + s;
    out_i[m] = i;
    out_j[m] = j;
    if (keep_history_) t.pass_k[m] = static_cast<std::int32_t>(k);
    m += dx * dx + dy * dy < cut * cut;
  }
  t.pass_i.resize(m);
  t.pass_j.resize(m);
  if (keep_history_) {
    t.pass_k.resize(m);
    t.pass_hist.resize(m);
    for (std::size_t q = 0; q < m; ++q) t.pass_hist[q] = t.hist[t.pass_k[q]];
  }
  ++compactions_;
}

}  // namespace shearcell
