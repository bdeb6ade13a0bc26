// Time integrators. Each step is  pre -> forces -> post -> (record) -> advance, so that a
// snapshot taken after `post` sees positions and full-step velocities of the same time.
//
//  Verlet (the paper's): velocity Verlet folded into one pass. The stored velocity is the
//    half-step one, v(t - dt/2); the output adds dt/2 a(t), and `advance` does the kick to
//    v(t + dt/2), the drift to x(t + dt) and predicts the velocity the next forces see,
//    u(t + dt) = v(t + dt/2) + dt/2 a(t), in one loop. Without that prediction the
//    dashpot lags half a step: e_n = 0.3 at t_c/dt = 60 came out 1.1% high, 4% off in t_c
//    at e_n = 0.01.
//  Euler: symplectic Euler, v += dt a(x, v); x += dt v (first order in the velocities).
//  Gear: 5-value Gear predictor-corrector for second-order equations (x, v, a and two
//    higher derivatives), with Gear's 5-value corrector constants for velocity-dependent
//    forces (19/90, 3/4, 1, 1/2, 1/12); 19/120 in place of 19/90 is the set for forces of
//    the positions alone. (3/16, 251/360, 1, 11/18, 1/6, 1/60) belong to the 6-value scheme.
//
// The list `Integrators` (below) drives the choices of numerics.integrator and
// make_integrator; adding one is a class here and an entry in the list. An integrator is
// called through its interface once per step (never per disk or contact).
#pragma once
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "model/state.hpp"
#include "numerics/chunks.hpp"
#include "numerics/neighbor.hpp"
#include "numerics/pair_pass.hpp"
#include "base/type_list.hpp"

namespace shearcell {

// What an integrator moves: the disks, with the packed copy of them the pair pass reads and
// the neighbour search's displacement bookkeeping.
struct Motion {
  Disks& d;
  PairScratch& pairs;
  NeighborSearch& search;
  double dt;
};
// What it reads to report full-step velocities.
struct MotionView {
  const Disks& d;
  double dt;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void init(Motion w) = 0;     // forces at t = 0 are computed
  virtual void pre(Motion w) = 0;      // before the forces of a step
  virtual void post(Motion w) = 0;     // after them (a snapshot is taken after post)
  virtual void advance(Motion w) = 0;  // to the next step
  // An integrator whose pre and post do nothing and whose advance is disk by disk may be run
  // in chunks inside the force pass's parallel region (run/fused_step.hpp): advance(w) is
  // then advance_chunk over [0, n) in chunks, then finish_advance with the largest result.
  virtual bool chunked() const { return false; }
  virtual double advance_chunk(Motion, std::size_t, std::size_t) { return 0; }
  virtual void finish_advance(Motion, double) {}
  virtual double out_v(MotionView w, std::size_t i, int c) const = 0;  // full-step velocity (c: 0 x, 1 y)
  virtual double out_w(MotionView w, std::size_t i) const = 0;
  virtual std::vector<double> state() const = 0;  // what a checkpoint carries
  virtual void restore(const std::vector<double>& s) = 0;
};

inline void copy_velocities(Disks& d);

class VerletIntegrator final : public Integrator {
 public:
  static constexpr const char* name = "verlet";
  static constexpr std::size_t state_per_disk = 0;  // numbers per disk in state()
  // The least t_c/dt it resolves (docs/accuracy.md, "The extremes"): below it a head-on
  // collision's e_n is off by more than 15% at some contact phase, and the test cells go
  // unstable below 6.
  static constexpr double min_tc_over_dt = 10;
  static constexpr const char* doc =
      "velocity Verlet (the paper's); damping and friction see the velocity predicted to full step";
  explicit VerletIntegrator(bool predict = true) : predict_(predict) {}
  void init(Motion w) override {  // forces at t = 0 already computed: v(0) -> v(-dt/2)
    kick(w, -0.5);
  }
  void pre(Motion) override {}
  void post(Motion) override {}
  double out_v(MotionView w, std::size_t i, int c) const override {
    const double* v = c == 0 ? w.d.vx.data() : w.d.vy.data();
    const double* f = c == 0 ? w.d.fx.data() : w.d.fy.data();
    return v[i] + 0.5 * w.dt * f[i] * w.d.inv_mass[i];
  }
  double out_w(MotionView w, std::size_t i) const override {
    return w.d.w[i] + 0.5 * w.dt * w.d.tq[i] * w.d.inv_inertia[i];
  }
  // Kick, drift and prediction in one pass, which also writes the packed copy the next
  // force pass reads (pair_pass.hpp), so that pass need not read the arrays again; split by
  // disk over the chunks' threads (numerics/chunks.hpp), the same bits for any count.
  void advance(Motion w) override {
    const int C = w.pairs.chunks;
    double vmax2[kMaxChunks] = {};
    for_chunks(C, [&](int c) { vmax2[c] = advance_range(w, chunk_begin(w.d.n, C, c), chunk_begin(w.d.n, C, c + 1)); });
    double m = vmax2[0];
    for (int c = 1; c < C; ++c) m = vmax(m, vmax2[c]);
    finish_advance(w, m);
  }
  bool chunked() const override { return true; }
  double advance_chunk(Motion w, std::size_t i0, std::size_t i1) override { return advance_range(w, i0, i1); }
  void finish_advance(Motion w, double vmax2) override {
    w.pairs.disk_valid = true;
    w.search.add_disk_motion(std::sqrt(vmax2) * w.dt);
  }
  void kick(Motion w, double frac) {
    Disks& d = w.d;
    for (std::size_t i = 0; i < d.n; ++i) {
      d.vx[i] += frac * w.dt * d.fx[i] * d.inv_mass[i];
      d.vy[i] += frac * w.dt * d.fy[i] * d.inv_mass[i];
      d.w[i] += frac * w.dt * d.tq[i] * d.inv_inertia[i];
    }
  }
  std::vector<double> state() const override { return {}; }
  void restore(const std::vector<double>&) override {}

 private:
  // The disks [i0, n), i0 a multiple of four; returns the largest |v|^2 among them.
  double advance_range(Motion w, std::size_t i0, std::size_t n) const {
    Disks& d = w.d;
    const double dt = w.dt, hdt = 0.5 * dt;
    double* __restrict x = d.x.data();
    double* __restrict y = d.y.data();
    double* __restrict vx = d.vx.data();
    double* __restrict vy = d.vy.data();
    double* __restrict om = d.w.data();
    double* __restrict px = d.ux.data();
    double* __restrict py = d.uy.data();
    double* __restrict pw = d.uw.data();
    const double* __restrict fx = d.fx.data();
    const double* __restrict fy = d.fy.data();
    const double* __restrict tq = d.tq.data();
    const double* __restrict im = d.inv_mass.data();
    const double* __restrict ii = d.inv_inertia.data();
    const double* __restrict rad = d.radius.data();
    PackedDisk* __restrict P = w.pairs.disk.data();
    double vmax2 = 0;
    std::size_t i = i0;
#if defined(SHEARCELL_SIMD4)
    V4 vm(0.0);
    for (; i + 4 <= n; i += 4) {
      const V4 ax = V4(_mm256_loadu_pd(fx + i)) * V4(_mm256_loadu_pd(im + i));
      const V4 ay = V4(_mm256_loadu_pd(fy + i)) * V4(_mm256_loadu_pd(im + i));
      const V4 aw = V4(_mm256_loadu_pd(tq + i)) * V4(_mm256_loadu_pd(ii + i));
      const V4 ux = V4(_mm256_loadu_pd(vx + i)) + V4(dt) * ax;
      const V4 uy = V4(_mm256_loadu_pd(vy + i)) + V4(dt) * ay;
      const V4 uw = V4(_mm256_loadu_pd(om + i)) + V4(dt) * aw;
      _mm256_storeu_pd(vx + i, ux.v);
      _mm256_storeu_pd(vy + i, uy.v);
      _mm256_storeu_pd(om + i, uw.v);
      const V4 X = V4(_mm256_loadu_pd(x + i)) + V4(dt) * ux;
      const V4 Y = V4(_mm256_loadu_pd(y + i)) + V4(dt) * uy;
      _mm256_storeu_pd(x + i, X.v);
      _mm256_storeu_pd(y + i, Y.v);
      const V4 qx = predict_ ? ux + V4(hdt) * ax : ux;
      const V4 qy = predict_ ? uy + V4(hdt) * ay : uy;
      const V4 qw = predict_ ? uw + V4(hdt) * aw : uw;
      _mm256_storeu_pd(px + i, qx.v);
      _mm256_storeu_pd(py + i, qy.v);
      _mm256_storeu_pd(pw + i, qw.v);
      vm = vmax(vm, ux * ux + uy * uy);
      const V4 A = _mm256_loadu_pd(rad + i);
      store_packed4(P + i, X.v, Y.v, qx.v, qy.v, (qw * A).v, A.v);
    }
    vmax2 = hmax(vm);
#endif
    for (; i < n; ++i) {
      const double ax = fx[i] * im[i], ay = fy[i] * im[i], aw = tq[i] * ii[i];
      const double ux = vx[i] + dt * ax, uy = vy[i] + dt * ay, uw = om[i] + dt * aw;
      vx[i] = ux;
      vy[i] = uy;
      om[i] = uw;
      x[i] = x[i] + dt * ux;
      y[i] = y[i] + dt * uy;
      px[i] = predict_ ? ux + hdt * ax : ux;
      py[i] = predict_ ? uy + hdt * ay : uy;
      pw[i] = predict_ ? uw + hdt * aw : uw;
      vmax2 = vmax(vmax2, ux * ux + uy * uy);
      P[i] = {x[i], y[i], px[i], py[i], pw[i] * rad[i], rad[i], 0.0, 0.0};
    }
    return vmax2;
  }
  bool predict_;
};

inline void copy_velocities(Disks& d) {
  d.ux = d.vx;
  d.uy = d.vy;
  d.uw = d.w;
}

class EulerIntegrator final : public Integrator {
 public:
  static constexpr const char* name = "euler";
  static constexpr std::size_t state_per_disk = 0;  // numbers per disk in state()
  // The least t_c/dt it resolves (docs/accuracy.md, "The extremes"): below it a head-on
  // collision's e_n is off by more than 15% at some contact phase, and the test cells go
  // unstable below 4.
  static constexpr double min_tc_over_dt = 10;
  static constexpr const char* doc = "symplectic Euler";
  void init(Motion) override {}
  void pre(Motion) override {}
  void post(Motion) override {}
  double out_v(MotionView w, std::size_t i, int c) const override { return c == 0 ? w.d.vx[i] : w.d.vy[i]; }
  double out_w(MotionView w, std::size_t i) const override { return w.d.w[i]; }
  void advance(Motion w) override { verlet_.advance(w); }  // the same kick-drift pass, no prediction
  bool chunked() const override { return true; }
  double advance_chunk(Motion w, std::size_t i0, std::size_t i1) override { return verlet_.advance_chunk(w, i0, i1); }
  void finish_advance(Motion w, double vmax2) override { verlet_.finish_advance(w, vmax2); }
  std::vector<double> state() const override { return {}; }
  void restore(const std::vector<double>&) override {}

 private:
  VerletIntegrator verlet_{false};
};

class GearIntegrator final : public Integrator {
 public:
  static constexpr const char* name = "gear";
  static constexpr std::size_t state_per_disk = 9;  // numbers per disk in state()
  // The least t_c/dt it resolves (docs/accuracy.md, "The extremes"): below it a head-on
  // collision's e_n is off by more than 15% at some contact phase, and the test cells go
  // unstable below 20 (its stability interval is about a third of Verlet's).
  static constexpr double min_tc_over_dt = 20;
  static constexpr const char* doc = "Gear 5-value predictor-corrector";
  // Higher derivatives, scaled: q2 = a, q3 = da/dt, q4 = d2a/dt2 for x, y and the spin.
  std::vector<double> ax, ay, aw, bx, by, bw, cx, cy, cw;
  void init(Motion w) override {
    const std::size_t n = w.d.n;
    for (auto* v : {&ax, &ay, &aw, &bx, &by, &bw, &cx, &cy, &cw}) v->assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      ax[i] = w.d.fx[i] * w.d.inv_mass[i];
      ay[i] = w.d.fy[i] * w.d.inv_mass[i];
      aw[i] = w.d.tq[i] * w.d.inv_inertia[i];
    }
  }
  void pre(Motion w) override {
    Disks& d = w.d;
    const double h = w.dt, h2 = h * h / 2, h3 = h * h * h / 6, h4 = h * h * h * h / 24;
    double vmax2 = 0;
    for (std::size_t i = 0; i < d.n; ++i) {
      d.x[i] += h * d.vx[i] + h2 * ax[i] + h3 * bx[i] + h4 * cx[i];
      d.y[i] += h * d.vy[i] + h2 * ay[i] + h3 * by[i] + h4 * cy[i];
      d.vx[i] += h * ax[i] + h2 * bx[i] + h3 * cx[i];
      d.vy[i] += h * ay[i] + h2 * by[i] + h3 * cy[i];
      d.w[i] += h * aw[i] + h2 * bw[i] + h3 * cw[i];
      ax[i] += h * bx[i] + h2 * cx[i];
      ay[i] += h * by[i] + h2 * cy[i];
      aw[i] += h * bw[i] + h2 * cw[i];
      bx[i] += h * cx[i];
      by[i] += h * cy[i];
      bw[i] += h * cw[i];
      vmax2 = std::max(vmax2, d.vx[i] * d.vx[i] + d.vy[i] * d.vy[i]);
    }
    copy_velocities(d);
    w.search.add_disk_motion(std::sqrt(vmax2) * h);
  }
  void post(Motion w) override {
    Disks& d = w.d;
    const double h = w.dt, s = h * h / 2;
    const double k0 = 19.0 / 90 * s, k1 = 3.0 / 4 * s / h, k3 = 1.0 / 2 * s * 6 / (h * h * h),
                 k4 = 1.0 / 12 * s * 24 / (h * h * h * h);
    auto fix = [&](double& q0, double& q1, double& a, double& b, double& c, double anew, bool pos) {
      const double e = anew - a;
      if (pos) q0 += k0 * e;
      q1 += k1 * e;
      a = anew;
      b += k3 * e;
      c += k4 * e;
    };
    double unused = 0;
    for (std::size_t i = 0; i < d.n; ++i) {
      fix(d.x[i], d.vx[i], ax[i], bx[i], cx[i], d.fx[i] * d.inv_mass[i], true);
      fix(d.y[i], d.vy[i], ay[i], by[i], cy[i], d.fy[i] * d.inv_mass[i], true);
      fix(unused, d.w[i], aw[i], bw[i], cw[i], d.tq[i] * d.inv_inertia[i], false);
    }
  }
  double out_v(MotionView w, std::size_t i, int c) const override { return c == 0 ? w.d.vx[i] : w.d.vy[i]; }
  double out_w(MotionView w, std::size_t i) const override { return w.d.w[i]; }
  void advance(Motion) override {}
  std::vector<double> state() const override {
    std::vector<double> s;
    for (const auto* v : {&ax, &ay, &aw, &bx, &by, &bw, &cx, &cy, &cw}) s.insert(s.end(), v->begin(), v->end());
    return s;
  }
  void restore(const std::vector<double>& s) override {
    const std::size_t n = s.size() / 9;
    std::size_t k = 0;
    for (auto* v : {&ax, &ay, &aw, &bx, &by, &bw, &cx, &cy, &cw}) {
      v->assign(s.begin() + k, s.begin() + k + n);
      k += n;
    }
  }
};

// The integrators, in the order of numerics.integrator's choices; the first is the default.
using Integrators = TypeList<VerletIntegrator, GearIntegrator, EulerIntegrator>;

// The least t_c/dt integrator i resolves (its min_tc_over_dt), and its name.
inline double integrator_floor(std::size_t i) {
  return visit_type(Integrators{}, i, [](auto t) { return decltype(t)::type::min_tc_over_dt; });
}
inline std::size_t integrator_state_per_disk(std::size_t i) {
  return visit_type(Integrators{}, i, [](auto t) { return decltype(t)::type::state_per_disk; });
}
inline std::string integrator_name(std::size_t i) {
  return visit_type(Integrators{}, i, [](auto t) { return std::string(decltype(t)::type::name); });
}

inline std::unique_ptr<Integrator> make_integrator(std::size_t i) {
  return visit_type(Integrators{}, i, [](auto t) -> std::unique_ptr<Integrator> {
    return std::make_unique<typename decltype(t)::type>();
  });
}

}  // namespace shearcell
