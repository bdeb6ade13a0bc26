// The force pass of one step: disk-disk pairs from the half table, disk-bump pairs,
// disks on the smooth rings, and the bottom friction of Eq. 7. One instantiation per
// combination of laws, picked once before the time loop (stepper.cpp), so the inner loops
// carry no per-contact dispatch; REC adds the bookkeeping of recording steps.
#pragma once
#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "world.hpp"

namespace shearcell {

template <NormalLaw NL, TangentialLaw TL, bool REC>
inline void wall_contacts(World& w, Recorder* rec, const Ring& ring, const std::vector<std::int32_t>& list,
                          std::vector<double>& hist, PartnerKind kind) {
  constexpr bool kHist = TL == TangentialLaw::Spring;
  Disks& d = w.d;
  const ContactParams& p = w.cfg.law;
  const double mu = w.cfg.mu_wall, dt = w.dt, R = ring.radius, om = ring.omega, vr = ring.radial_speed;
  const double side = ring.inner ? -1.0 : 1.0;  // normal from the disk to the wall = side * r_hat
  double maxd = w.max_delta;
  for (std::size_t k = 0; k < list.size(); ++k) {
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
    const ContactForce cf = contact_force<NL, TL>(p, mu, nx, ny, delta, d.ux[i] - wx, d.uy[i] - wy,
                                                  d.uw[i] * ai, xi, dt);
    const double Fx = -cf.fn * nx - cf.ft * ny, Fy = -cf.fn * ny + cf.ft * nx;
    d.fx[i] += Fx;
    d.fy[i] += Fy;
    d.tq[i] += ai * cf.ft;
    maxd = std::max(maxd, delta);
    if constexpr (REC) {
      const double cx = x + ai * nx, cy = y + ai * ny;
      (ring.inner ? rec->torque_inner : rec->torque_outer) += -(cx * Fy - cy * Fx);
      rec->elastic_energy += 0.5 * p.k_n * delta * delta;
      rec->max_overlap = std::max(rec->max_overlap, delta);
      ++rec->n_contacts;
      if (rec->want_contacts)
        rec->rows.push_back({i, 0, kind, float(nx), float(ny), float(cf.fn), float(cf.ft)});
    }
  }
  w.max_delta = maxd;
}

template <NormalLaw NL, TangentialLaw TL, bool BF, bool REC>
void compute_forces(World& w, Recorder* rec) {
  constexpr bool kHist = TL == TangentialLaw::Spring;
  Disks& d = w.d;
  const Bumps& b = w.b;
  NeighborTable& t = w.table;
  const ContactParams p = w.cfg.law;  // by value: stores through fx[j] cannot alias it
  const std::int32_t* __restrict start = t.start.data();
  const std::int32_t* __restrict nbr = t.nbr.data();
  const double mu = w.cfg.mu_disk, mub = w.cfg.mu_bump, dt = w.dt;
  const std::size_t n = d.n;
  double* __restrict fx = d.fx.data();
  double* __restrict fy = d.fy.data();
  double* __restrict tq = d.tq.data();
  const double* __restrict x = d.x.data();
  const double* __restrict y = d.y.data();
  const double* __restrict vx = d.ux.data();
  const double* __restrict vy = d.uy.data();
  const double* __restrict om = d.uw.data();
  const double* __restrict rad = d.radius.data();
  std::fill(fx, fx + n, 0.0);
  std::fill(fy, fy + n, 0.0);
  std::fill(tq, tq + n, 0.0);
  double maxd = 0;
  double dummy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], wai = om[i] * rad[i], ai = rad[i];
    double fxi = 0, fyi = 0, tqi = 0;
    for (std::int32_t k = start[i], e = start[i + 1]; k < e; ++k) {
      const std::int32_t j = nbr[k];
      const double dx = x[j] - xi, dy = y[j] - yi, sum = ai + rad[j];
      const double r2 = dx * dx + dy * dy;
      double& h = kHist ? t.hist[k] : dummy;
      if (r2 >= sum * sum) {
        if constexpr (kHist) h = 0;
        continue;
      }
      const double dist = std::sqrt(r2), inv = 1.0 / dist;
      const double nx = dx * inv, ny = dy * inv, delta = sum - dist;
      const ContactForce cf = contact_force<NL, TL>(p, mu, nx, ny, delta, vxi - vx[j], vyi - vy[j],
                                                    wai + om[j] * rad[j], h, dt);
      const double Fx = -cf.fn * nx - cf.ft * ny, Fy = -cf.fn * ny + cf.ft * nx;
      fxi += Fx;
      fyi += Fy;
      tqi += ai * cf.ft;
      fx[j] -= Fx;
      fy[j] -= Fy;
      tq[j] += rad[j] * cf.ft;
      maxd = std::max(maxd, delta);
      if constexpr (REC) {
        rec->elastic_energy += 0.5 * p.k_n * delta * delta;
        rec->max_overlap = std::max(rec->max_overlap, delta);
        ++rec->n_contacts;
        if (rec->want_contacts)
          rec->rows.push_back({static_cast<std::int32_t>(i), j, kDisk, float(nx), float(ny), float(cf.fn), float(cf.ft)});
      }
    }
    for (std::int32_t k = t.bstart[i], e = t.bstart[i + 1]; k < e; ++k) {
      const std::int32_t j = t.bnbr[k];
      const double dx = b.x[j] - xi, dy = b.y[j] - yi, aj = b.radius[j], sum = ai + aj;
      const double r2 = dx * dx + dy * dy;
      double& h = kHist ? t.bhist[k] : dummy;
      if (r2 >= sum * sum) {
        if constexpr (kHist) h = 0;
        continue;
      }
      const double dist = std::sqrt(r2), inv = 1.0 / dist;
      const double nx = dx * inv, ny = dy * inv, delta = sum - dist;
      const ContactForce cf = contact_force<NL, TL>(p, mub, nx, ny, delta, vxi - b.vx[j], vyi - b.vy[j],
                                                    wai + b.w[j] * aj, h, dt);
      const double Fx = -cf.fn * nx - cf.ft * ny, Fy = -cf.fn * ny + cf.ft * nx;
      fxi += Fx;
      fyi += Fy;
      tqi += ai * cf.ft;
      maxd = std::max(maxd, delta);
      if constexpr (REC) {
        const bool inner = static_cast<std::size_t>(j) < b.n_inner;
        const double cx = xi + ai * nx, cy = yi + ai * ny;
        (inner ? rec->torque_inner : rec->torque_outer) += -(cx * Fy - cy * Fx);
        rec->elastic_energy += 0.5 * p.k_n * delta * delta;
        rec->max_overlap = std::max(rec->max_overlap, delta);
        ++rec->n_contacts;
        if (rec->want_contacts) {
          const auto jj = inner ? j : j - static_cast<std::int32_t>(b.n_inner);
          rec->rows.push_back({static_cast<std::int32_t>(i), jj, inner ? kInnerBump : kOuterBump,
                               float(nx), float(ny), float(cf.fn), float(cf.ft)});
        }
      }
    }
    fx[i] += fxi;
    fy[i] += fyi;
    tq[i] += tqi;
  }
  w.max_delta = maxd;
  if (w.cfg.walls_enabled) {
    wall_contacts<NL, TL, REC>(w, rec, w.inner, t.win, t.win_hist, kInnerWall);
    wall_contacts<NL, TL, REC>(w, rec, w.outer, t.wout, t.wout_hist, kOuterWall);
  }
  if constexpr (BF) {
    // Eq. 7, regularised below v_reg and capped at m v / dt so that friction stops a disk
    // but never reverses it; a disk at rest feels nothing.
    const double vreg = w.cfg.v_reg;
    const double* __restrict mug = w.mu_g.data();
    const double* __restrict mdt = w.m_over_dt.data();
    for (std::size_t i = 0; i < n; ++i) {
      const double speed = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i]);
      const double c = std::min(mug[i] / std::max(speed, vreg), mdt[i]);
      fx[i] -= c * vx[i];
      fy[i] -= c * vy[i];
    }
  }
}

}  // namespace shearcell
