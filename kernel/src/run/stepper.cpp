#include "run/stepper.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "model/derived.hpp"
#include "base/flush_subnormals.hpp"
#include "numerics/integrators.hpp"
#include "run/forces.hpp"
#include "run/fused_step.hpp"

namespace shearcell {

namespace {

// The largest distance a disk may move in one step: half the overlap bound. Two disks then
// close in by at most the bound per step, so a head-on pass through each other (an overlap
// growing to the sum of the radii) cannot skip the window where the overlap check fires.
double max_step_motion(const World& w) { return 0.5 * w.cfg.max_overlap_fraction * w.min_radius; }

[[noreturn]] void unstable(const World& w) {
  // Slow path: find the worst disk to name it.
  std::size_t worst = 0;
  double bad = -1;
  for (std::size_t i = 0; i < w.d.n; ++i) {
    if (!std::isfinite(w.d.x[i] + w.d.y[i] + w.d.vx[i] + w.d.vy[i] + w.d.w[i] + w.d.fx[i] + w.d.fy[i] + w.d.tq[i])) {
      worst = i;
      bad = INFINITY;
      break;
    }
  }
  std::ostringstream m;
  m.precision(6);
  if (bad == INFINITY) {
    m << "unstable at t = " << w.t << " s: disk " << worst
      << " has a non-finite position, velocity, spin, force or torque (reduce numerics.dt, or check the radii and masses)";
  } else if (w.search.max_step_motion() > max_step_motion(w)) {
    std::size_t fast = 0;
    double v2 = 0;
    for (std::size_t i = 0; i < w.d.n; ++i) {
      const double s = w.d.vx[i] * w.d.vx[i] + w.d.vy[i] * w.d.vy[i];
      if (s > v2) v2 = s, fast = i;
    }
    m << "unstable at t = " << w.t << " s: a disk moved " << w.search.max_step_motion()
      << " m in one step, more than half the overlap bound (" << max_step_motion(w)
      << " m = max_overlap_fraction / 2 of the smallest radius): contacts would be passed through; fastest disk now "
      << fast << " at " << std::sqrt(v2) << " m/s (reduce numerics.dt or the speeds)";
  } else {
    const NeighborTable& t = w.table;
    double worst_delta = 0;
    std::size_t wi = 0;
    long wj = -1;
    for (std::size_t i = 0; i < w.d.n; ++i)
      for (std::int32_t k = t.start[i]; k < t.start[i + 1]; ++k) {
        const std::int32_t j = t.nbr[k];
        const double delta = w.d.radius[i] + w.d.radius[j] - std::hypot(w.d.x[j] - w.d.x[i], w.d.y[j] - w.d.y[i]);
        if (delta > worst_delta) worst_delta = delta, wi = i, wj = j;
      }
    m << "unstable at t = " << w.t << " s: overlap " << w.max_delta << " m exceeds "
      << w.cfg.max_overlap_fraction << " of the smallest radius (" << w.min_radius << " m)";
    if (wj >= 0) m << "; largest disk-disk overlap between disks " << wi << " and " << wj;
    else m << " at a wall contact";
    if (w.step == 0) m << " (the disks start overlapping: move them apart)";
    else m << " (reduce numerics.dt, the ring speed or protocol.compression_rate)";
  }
  throw UnstableError(m.str());
}

// Every entry point that advances the state runs with flush-to-zero and
// denormals-are-zero (base/flush_subnormals.hpp: a packing at rest).
template <class L>
class StepperImpl final : public Stepper {
 public:
  explicit StepperImpl(std::shared_ptr<Integrator> integ) : integ_(std::move(integ)) {}

  void init(World& w, const Schedule& s) override {
    const FlushSubnormals ftz;
    set_rings(w, s, w.t);
    w.search.build(w.d, w.b, w.inner, w.outer, w.table);
    copy_velocities(w.d);
    compute_forces<L, false>(w, nullptr);
    integ_->init(motion(w));
  }

  void steps(World& w, const Schedule& s, long n) override {
    const FlushSubnormals ftz;
    const double bound = w.cfg.max_overlap_fraction * w.min_radius;
    for (long k = 0; k < n; ++k) {
      set_rings(w, s, w.t);
      integ_->pre(motion(w));
      maintain_search(w);
      if (!forces_and_advance(w, bound)) unstable(w);
      tick(w);
    }
    check_finite(w);
  }

  double floor_steps(World& w, const Schedule& s, long n) override {
    using Clock = std::chrono::steady_clock;
    const FlushSubnormals ftz;
    Clock::duration search{};
    for (long k = 0; k < n; ++k) {
      set_rings(w, s, w.t);
      integ_->pre(motion(w));
      // The search runs as in steps() (its table is what the forces read), timed apart: a
      // rebuild every ~10^3 steps and a refresh every ~20, so two clock reads each cost nothing.
      maintain_search(w, [&](auto&& work) {
        const auto t0 = Clock::now();
        work();
        search += Clock::now() - t0;
      });
      forces_and_advance(w, INFINITY);
      tick(w);
    }
    return std::chrono::duration<double>(search).count();
  }

  void begin_recorded(World& w, const Schedule& s, Recorder& rec) override {
    const FlushSubnormals ftz;
    advance_forces<true>(w, s, &rec);
  }
  void finish_recorded(World& w) override {
    const FlushSubnormals ftz;
    integ_->advance(motion(w));
    tick(w);
  }

  double out_vx(const World& w, std::size_t i) const override { return integ_->out_v({w.d, w.dt}, i, 0); }
  double out_vy(const World& w, std::size_t i) const override { return integ_->out_v({w.d, w.dt}, i, 1); }
  double out_w(const World& w, std::size_t i) const override { return integ_->out_w({w.d, w.dt}, i); }
  std::vector<double> integrator_state() const override { return integ_->state(); }
  void restore_integrator(const std::vector<double>& s) override { integ_->restore(s); }

 private:
  static Motion motion(World& w) { return {w.d, w.pairs, w.search, w.dt}; }
  template <bool REC>
  void advance_forces(World& w, const Schedule& s, Recorder* rec) {
    set_rings(w, s, w.t);
    integ_->pre(motion(w));
    maintain_search(w);
    compute_forces<L, REC>(w, rec);
    if (w.max_delta > w.cfg.max_overlap_fraction * w.min_radius) unstable(w);
    integ_->post(motion(w));
  }
  // The table rebuilt or the near list refreshed when the displacements ask for it; `run`
  // calls the work (the floor times it apart).
  struct Untimed {
    template <class F>
    void operator()(F&& work) const { work(); }
  };
  template <class Run = Untimed>
  static void maintain_search(World& w, Run&& run = Run{}) {
    if (w.search.needs_rebuild(w.inner, w.outer)) run([&] { w.search.build(w.d, w.b, w.inner, w.outer, w.table); });
    else if (w.search.needs_compaction()) run([&] { w.search.compact(w.d, w.table); });
  }
  // The forces of an unrecorded step and the integrator's advance; false, the disks not
  // advanced, when an overlap exceeds `bound`. On several threads with an integrator that
  // can, in one parallel region (run/fused_step.hpp), with the same bits.
  bool forces_and_advance(World& w, double bound) {
    if (w.pairs.chunks > 1 && integ_->chunked())
      return w.cfg.mu_bottom > 0 ? fused_step<L, true>(w, *integ_, motion(w), bound)
                                 : fused_step<L, false>(w, *integ_, motion(w), bound);
    compute_forces<L, false>(w, nullptr);
    if (w.max_delta > bound) return false;
    integ_->post(motion(w));
    integ_->advance(motion(w));
    return true;
  }
  static void tick(World& w) {
    ++w.step;
    w.t = static_cast<double>(w.step) * w.dt;
  }
  // Once per batch of steps, outside the inner loop: a NaN or infinity anywhere in the disks'
  // positions, velocities or spins makes the sum non-finite (and stays: NaN propagates); the
  // largest one-step motion is kept by the integrators' neighbour bookkeeping.
  static void check_finite(const World& w) {
    const Disks& d = w.d;
    double s = 0;
    for (std::size_t i = 0; i < d.n; ++i) s += (d.x[i] + d.y[i]) + (d.vx[i] + d.vy[i]) + d.w[i];
    if (!std::isfinite(s) || w.search.max_step_motion() > max_step_motion(w)) unstable(w);
  }
  std::shared_ptr<Integrator> integ_;
};

// Two force passes over one integrator: the preparation law (protocol.preparation_tangential_law)
// until the measured phase (shear) starts, the run's law from then on. The time loop already
// ends its batches at that start; steps() splits a batch that would cross it all the same.
class PhasedStepper final : public Stepper {
 public:
  PhasedStepper(std::unique_ptr<Stepper> prep, std::unique_ptr<Stepper> main)
      : prep_(std::move(prep)), main_(std::move(main)) {}
  void init(World& w, const Schedule& s) override { at(w, s).init(w, s); }
  void steps(World& w, const Schedule& s, long n) override {
    const long to_measured = measured_step(w, s) - w.step;
    if (to_measured > 0 && to_measured < n) {
      prep_->steps(w, s, to_measured);
      n -= to_measured;
    }
    at(w, s).steps(w, s, n);
  }
  double floor_steps(World& w, const Schedule& s, long n) override {
    const long to_measured = measured_step(w, s) - w.step;
    double search = 0;
    if (to_measured > 0 && to_measured < n) {
      search += prep_->floor_steps(w, s, to_measured);
      n -= to_measured;
    }
    return search + at(w, s).floor_steps(w, s, n);
  }
  void begin_recorded(World& w, const Schedule& s, Recorder& rec) override {
    active_ = &at(w, s);
    active_->begin_recorded(w, s, rec);
  }
  void finish_recorded(World& w) override { active_->finish_recorded(w); }
  double out_vx(const World& w, std::size_t i) const override { return main_->out_vx(w, i); }
  double out_vy(const World& w, std::size_t i) const override { return main_->out_vy(w, i); }
  double out_w(const World& w, std::size_t i) const override { return main_->out_w(w, i); }
  std::vector<double> integrator_state() const override { return main_->integrator_state(); }
  void restore_integrator(const std::vector<double>& s) override { main_->restore_integrator(s); }

 private:
  static long measured_step(const World& w, const Schedule& s) { return std::lround(s.measured_start() / w.dt); }
  Stepper& at(const World& w, const Schedule& s) { return w.step < measured_step(w, s) ? *prep_ : *main_; }
  std::unique_ptr<Stepper> prep_, main_;
  Stepper* active_ = nullptr;
};

// The force pass of one law, over the given integrator.
std::unique_ptr<Stepper> stepper_for(const LawChoice& l, const std::shared_ptr<Integrator>& integ) {
  return visit_type(ElasticLaws{}, l.elastic, [&](auto e) {
    return visit_type(DampingLaws{}, l.damping, [&](auto d) {
      return visit_type(TangentialLaws{}, l.tangential, [&](auto t) -> std::unique_ptr<Stepper> {
        using L = Law<typename decltype(e)::type, typename decltype(d)::type, typename decltype(t)::type>;
        return std::make_unique<StepperImpl<L>>(integ);
      });
    });
  });
}

}  // namespace

// One force pass per law of the three lists (model/laws/laws.hpp), chosen here once; two
// when the preparation has a law of its own.
std::unique_ptr<Stepper> make_stepper(const Config& c) {
  std::shared_ptr<Integrator> integ = make_integrator(c.integrator);
  if (c.prep_tangential == 0) return stepper_for(c.laws, integ);
  return std::make_unique<PhasedStepper>(stepper_for(preparation_laws(c), integ), stepper_for(c.laws, integ));
}

}  // namespace shearcell
