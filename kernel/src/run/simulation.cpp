#include "run/simulation.hpp"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "io/os_file.hpp"

#include "model/derived.hpp"
#include "numerics/integrators.hpp"
#include "base/interrupt.hpp"
#include "world/scene.hpp"

namespace shearcell {

namespace {

long to_step(double t, double dt) { return std::lround(t / dt); }

// No result holds a NaN or an infinity: the stepper checks once per batch of steps, and this
// covers what was recorded after its last check.
void check_finite_output(const OutputBuffers& o) {
  const std::size_t n = std::max<std::size_t>(o.n, 1);
  auto scan = [&](const std::vector<double>& v, std::size_t per_snap, const char* what) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k])) {
        const std::size_t snap = k / per_snap;
        std::ostringstream m;
        m << "unstable: snapshot " << snap << " (t = " << (snap < o.snap_time.size() ? o.snap_time[snap] : NAN)
          << " s) holds a non-finite " << what << " of disk " << (k % per_snap) * n / per_snap
          << "; no result written (reduce numerics.dt, or check the radii and masses)";
        throw UnstableError(m.str());
      }
  };
  scan(o.pos, 2 * n, "position");
  scan(o.vel, 2 * n, "velocity");
  scan(o.spin, n, "spin");
  for (std::size_t s = 0; s < o.obs.size(); ++s)
    for (std::size_t k = 0; k < o.obs[s].size(); ++k)
      if (!std::isfinite(o.obs[s][k]))
        throw UnstableError("unstable: observable " + std::string(kObservableNames[k]) + " at t = " +
                            std::to_string(o.obs_time[s]) + " s is not finite; no result written");
}

std::string hms(double s) {
  char buf[32];
  const long x = std::lround(std::max(0.0, s));
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", x / 3600, (x / 60) % 60, x % 60);
  return buf;
}

}  // namespace

Simulation::Simulation(Config c) {
  w_.cfg = std::move(c);
  s_ = build_scene(w_);
  double rmax = 0;
  for (double r : w_.d.radius) rmax = std::max(rmax, r);
  for (double r : w_.b.radius) rmax = std::max(rmax, r);
  w_.search.setup(w_.d.n, w_.b.n, s_.extent, rmax, w_.cfg.skin, w_.cfg.near_skin,
                  needs_history(w_.cfg), w_.cfg.walls_enabled);
  w_.search.reserve(w_.table);
  stepper_ = make_stepper(w_.cfg);
  out_.n = w_.d.n;
  rec_.want_contacts = w_.cfg.write_contacts;
  rec_.rows.reserve(8 * w_.d.n);
}

long Simulation::total_steps() const { return to_step(s_.end, w_.dt); }

void Simulation::init() { stepper_->init(w_, s_); }
void Simulation::advance(long steps) { stepper_->steps(w_, s_, steps); }
double Simulation::advance_floor(long steps) { return stepper_->floor_steps(w_, s_, steps); }

ObservableRow Simulation::observe() {
  const bool keep = rec_.want_contacts;
  rec_.want_contacts = true;
  record(false, true);
  rec_.want_contacts = keep;
  ObservableRow row = out_.obs.back();
  out_.obs.pop_back();
  out_.obs_step.pop_back();
  out_.obs_time.pop_back();
  return row;
}

void Simulation::record(bool snapshot, bool observable) {
  rec_.reset();
  stepper_->recorded_step(w_, s_, rec_, [&] {
    const Disks& d = w_.d;
    if (snapshot) {
      out_.snap_step.push_back(w_.step);
      out_.snap_time.push_back(w_.t);
      for (std::size_t i = 0; i < d.n; ++i) {
        out_.pos.push_back(d.x[i]);
        out_.pos.push_back(d.y[i]);
        out_.vel.push_back(stepper_->out_vx(w_, i));
        out_.vel.push_back(stepper_->out_vy(w_, i));
        out_.spin.push_back(stepper_->out_w(w_, i));
      }
      if (w_.cfg.write_contacts) {
        out_.contacts.insert(out_.contacts.end(), rec_.rows.begin(), rec_.rows.end());
        out_.contact_offset.push_back(static_cast<std::int64_t>(out_.contacts.size()));
      }
    }
    if (observable) {
      double et = 0, er = 0;
      for (std::size_t i = 0; i < d.n; ++i) {
        const double vx = stepper_->out_vx(w_, i), vy = stepper_->out_vy(w_, i), om = stepper_->out_w(w_, i);
        et += 0.5 * d.mass[i] * (vx * vx + vy * vy);
        er += 0.5 * (d.mass[i] * d.radius[i] * d.radius[i] / 2) * om * om;
      }
      out_.obs_step.push_back(w_.step);
      out_.obs_time.push_back(w_.t);
      out_.obs.push_back({et, er, rec_.elastic_energy, rec_.torque_inner, rec_.torque_outer, static_cast<double>(rec_.n_contacts),
                          rec_.max_overlap, w_.inner.angle, w_.outer.radius});
    }
  });
}

int Simulation::run(const RunOptions& o) {
  const Events e = plan_events(o);
  install_interrupt_handlers();
  Loop l = start_or_resume(o, e);
  if (!time_loop(o, e, l)) return kInterrupted;
  finish(o, e, l);
  return kOk;
}

Simulation::Events Simulation::plan_events(const RunOptions& o) const {
  const Config& c = w_.cfg;
  Events e;
  e.end = total_steps();
  const double measured_start = s_.measured_start();
  e.measured = to_step(measured_start, w_.dt);
  // intervals longer than the run mean "once": capped there, so that the step counts fit
  const double span = s_.end + w_.dt;
  e.obs_every = std::max(1L, to_step(std::min(c.observables_interval, span), w_.dt));
  e.ckpt_every = std::max(1L, to_step(std::min(c.checkpoint_interval, span), w_.dt));
  e.stop = o.stop_at >= 0 ? to_step(std::min(o.stop_at, span), w_.dt) : -1;
  for (int k = 0; k < c.snap_count; ++k)
    e.snaps.push_back(to_step(measured_start + c.snap_start + k * c.snap_interval, w_.dt));
  return e;
}

Simulation::Loop Simulation::start_or_resume(const RunOptions& o, const Events& e) {
  const Config& c = w_.cfg;
  {
    const std::string cfg = c.resolved.dump();
    config_hash_ = Sha256::of(cfg.data(), cfg.size());
  }
  bool resumed = false;
  if (o.resume) {
    // The integrator state a checkpoint must hold: what init() would make (Gear: 9 per disk).
    const std::size_t integ = integrator_state_per_disk(c.integrator) * w_.d.n;
    const CheckpointShape shape = checkpoint_shape(w_, integ, e.end, e.snaps.size(),
                                                   static_cast<std::size_t>(e.end / e.obs_every + 1), git_revision());
    std::string why;
    try {
      read_checkpoint(o.out_path, shape);
      resumed = true;
    } catch (const ConfigError& err) {
      if (!o.or_start) throw;
      why = err.what();
    } catch (const DamagedFile& err) {
      if (!o.or_start) throw;
      why = err.what();
    }
    if (!resumed) std::cerr << "shearcell: not resuming (" << why << "); starting afresh\n";
  }
  if (!resumed) {
    remove_checkpoint(o.out_path);
    out_.snap_step.reserve(e.snaps.size());
    out_.pos.reserve(e.snaps.size() * 2 * w_.d.n);
    out_.vel.reserve(e.snaps.size() * 2 * w_.d.n);
    out_.spin.reserve(e.snaps.size() * w_.d.n);
    out_.initial_pos.reserve(2 * w_.d.n);
    for (std::size_t i = 0; i < w_.d.n; ++i) {
      out_.initial_pos.push_back(w_.d.x[i]);
      out_.initial_pos.push_back(w_.d.y[i]);
    }
    init();
  }
  Loop l;
  while (l.next_snap < e.snaps.size() && e.snaps[l.next_snap] < w_.step) ++l.next_snap;
  l.step0 = w_.step;
  l.wall0 = std::chrono::steady_clock::now();
  return l;
}

bool Simulation::time_loop(const RunOptions& o, const Events& e, Loop& l) {
  auto last_progress = l.wall0;
  constexpr long kBatch = 2048;  // how often the clock and the interrupt flag are looked at
  while (w_.step < e.end) {
    const long s = w_.step;
    if (s > l.step0 && s % e.ckpt_every == 0 && s != e.end) write_checkpoint(o.out_path);
    if (interrupt_requested() || s == e.stop) {
      write_checkpoint(o.out_path);
      std::cerr << "shearcell: interrupted at t = " << w_.t << " s; continue with --resume\n";
      return false;
    }
    if (s == e.measured && out_.compressed_pos.empty()) {
      for (std::size_t i = 0; i < w_.d.n; ++i) {
        out_.compressed_pos.push_back(w_.d.x[i]);
        out_.compressed_pos.push_back(w_.d.y[i]);
      }
    }
    const bool snap = l.next_snap < e.snaps.size() && e.snaps[l.next_snap] == s;
    const bool obs = s % e.obs_every == 0;
    if (snap || obs) {
      record(snap, obs);
      if (snap) ++l.next_snap;
      continue;
    }
    long next = std::min(e.end, (s / kBatch + 1) * kBatch);
    next = std::min(next, (s / e.obs_every + 1) * e.obs_every);
    next = std::min(next, (s / e.ckpt_every + 1) * e.ckpt_every);
    if (l.next_snap < e.snaps.size()) next = std::min(next, e.snaps[l.next_snap]);
    if (s < e.measured) next = std::min(next, e.measured);
    if (e.stop > s) next = std::min(next, e.stop);
    stepper_->steps(w_, s_, next - s);

    if (o.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_progress).count() >= w_.cfg.progress_interval) {
        last_progress = now;
        progress_line(e, l);
      }
    }
  }
  return true;
}

void Simulation::progress_line(const Events& e, const Loop& l) const {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - l.wall0).count();
  const double rate = (w_.step - l.step0) / el;
  std::fprintf(stderr, "shearcell: t = %.2f s (%s) %5.1f%% %.0f steps/s ETA %s\n", w_.t, s_.phase_at(w_.t).name.c_str(),
               100.0 * w_.step / e.end, rate, hms((e.end - w_.step) / rate).c_str());
}

void Simulation::finish(const RunOptions& o, const Events& e, Loop& l) {
  const Config& c = w_.cfg;
  // The last snapshot may fall on the end of shear (the config allows it), a step the loop
  // never stands on; anything left unrecorded would be a file short of its schedule.
  if (l.next_snap < e.snaps.size() && e.snaps[l.next_snap] == w_.step) {
    record(true, false);
    ++l.next_snap;
  }
  if (l.next_snap != e.snaps.size())
    throw std::logic_error("snapshot " + std::to_string(l.next_snap) + " at step " + std::to_string(e.snaps[l.next_snap]) +
                           " lies beyond the run's last step " + std::to_string(w_.step));
  // a file short of its schedule is never written (its snapshots are what the analysis averages)
  if (out_.snap_time.size() != static_cast<std::size_t>(c.snap_count))
    throw std::logic_error("the run recorded " + std::to_string(out_.snap_time.size()) + " of its " +
                           std::to_string(c.snap_count) + " snapshots; no result written");
  if (out_.compressed_pos.empty())
    for (std::size_t i = 0; i < w_.d.n; ++i) {
      out_.compressed_pos.push_back(w_.d.x[i]);
      out_.compressed_pos.push_back(w_.d.y[i]);
    }
  const RunInfo info{git_revision(), s_.phases, s_.measured};
  check_finite_output(out_);
  write_h5md(o.out_path, w_, out_, info);
  remove_checkpoint(o.out_path);
  if (o.progress) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - l.wall0).count();
    std::fprintf(stderr, "shearcell: done, %ld steps in %.1f s (%.2f ns per particle-step), wrote %s\n",
                 w_.step - l.step0, el, el * 1e9 / std::max(1.0, double(w_.step - l.step0) * w_.d.n), o.out_path.c_str());
  }
}

// Checkpoints: io/checkpoint.hpp.
void Simulation::write_checkpoint(const std::string& out) {
  shearcell::write_checkpoint(out, w_, out_, stepper_->integrator_state(), config_hash_, git_revision(), ckpt_);
}

void Simulation::read_checkpoint(const std::string& out, const CheckpointShape& shape) {
  stepper_->restore_integrator(shearcell::read_checkpoint(out, shape, w_, out_, ckpt_));
}

}  // namespace shearcell
