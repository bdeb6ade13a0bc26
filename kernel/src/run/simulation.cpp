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
  const Config& c = w_.cfg;
  const long n_end = total_steps();
  const long shear_step = to_step(s_.shear_start, w_.dt);
  // intervals longer than the run mean "once": capped there, so that the step counts fit
  const double span = s_.end + w_.dt;
  const long obs_every = std::max(1L, to_step(std::min(c.observables_interval, span), w_.dt));
  const long ckpt_every = std::max(1L, to_step(std::min(c.checkpoint_interval, span), w_.dt));
  const long stop_step = o.stop_at >= 0 ? to_step(std::min(o.stop_at, span), w_.dt) : -1;
  std::vector<long> snaps;
  for (int k = 0; k < c.snap_count; ++k)
    snaps.push_back(to_step(s_.shear_start + c.snap_start + k * c.snap_interval, w_.dt));

  install_interrupt_handlers();
  {
    const std::string cfg = c.resolved.dump();
    config_hash_ = Sha256::of(cfg.data(), cfg.size());
  }
  bool resumed = false;
  if (o.resume) {
    // The integrator state a checkpoint must hold: what init() would make (Gear: 9 per disk).
    const std::size_t integ = integrator_state_per_disk(c.integrator) * w_.d.n;
    const CheckpointShape shape =
        checkpoint_shape(w_, integ, n_end, snaps.size(), static_cast<std::size_t>(n_end / obs_every + 1), git_revision());
    std::string why;
    try {
      read_checkpoint(o.out_path, shape);
      resumed = true;
    } catch (const ConfigError& e) {
      if (!o.or_start) throw;
      why = e.what();
    } catch (const DamagedFile& e) {
      if (!o.or_start) throw;
      why = e.what();
    }
    if (!resumed) std::cerr << "shearcell: not resuming (" << why << "); starting afresh\n";
  }
  if (!resumed) {
    remove_checkpoint(o.out_path);
    out_.snap_step.reserve(snaps.size());
    out_.pos.reserve(snaps.size() * 2 * w_.d.n);
    out_.vel.reserve(snaps.size() * 2 * w_.d.n);
    out_.spin.reserve(snaps.size() * w_.d.n);
    out_.initial_pos.reserve(2 * w_.d.n);
    for (std::size_t i = 0; i < w_.d.n; ++i) {
      out_.initial_pos.push_back(w_.d.x[i]);
      out_.initial_pos.push_back(w_.d.y[i]);
    }
    init();
  }
  std::size_t next_snap = 0;
  while (next_snap < snaps.size() && snaps[next_snap] < w_.step) ++next_snap;

  const auto wall0 = std::chrono::steady_clock::now();
  auto last_progress = wall0;
  const long step0 = w_.step;
  constexpr long kBatch = 2048;  // how often the clock and the interrupt flag are looked at
  while (w_.step < n_end) {
    const long s = w_.step;
    if (s > step0 && s % ckpt_every == 0 && s != n_end) write_checkpoint(o.out_path);
    if (interrupt_requested() || s == stop_step) {
      write_checkpoint(o.out_path);
      std::cerr << "shearcell: interrupted at t = " << w_.t << " s; continue with --resume\n";
      return kInterrupted;
    }
    if (s == shear_step && out_.compressed_pos.empty()) {
      for (std::size_t i = 0; i < w_.d.n; ++i) {
        out_.compressed_pos.push_back(w_.d.x[i]);
        out_.compressed_pos.push_back(w_.d.y[i]);
      }
    }
    const bool snap = next_snap < snaps.size() && snaps[next_snap] == s;
    const bool obs = s % obs_every == 0;
    if (snap || obs) {
      record(snap, obs);
      if (snap) ++next_snap;
      continue;
    }
    long next = std::min(n_end, (s / kBatch + 1) * kBatch);
    next = std::min(next, (s / obs_every + 1) * obs_every);
    next = std::min(next, (s / ckpt_every + 1) * ckpt_every);
    if (next_snap < snaps.size()) next = std::min(next, snaps[next_snap]);
    if (s < shear_step) next = std::min(next, shear_step);
    if (stop_step > s) next = std::min(next, stop_step);
    stepper_->steps(w_, s_, next - s);

    const auto now = std::chrono::steady_clock::now();
    if (o.progress && std::chrono::duration<double>(now - last_progress).count() >= c.progress_interval) {
      last_progress = now;
      const double el = std::chrono::duration<double>(now - wall0).count();
      const double rate = (w_.step - step0) / el;
      const char* phase = w_.t < s_.compression_end ? "compression" : w_.t < s_.shear_start ? "relaxation" : "shear";
      std::fprintf(stderr, "shearcell: t = %.2f s (%s) %5.1f%% %.0f steps/s ETA %s\n", w_.t, phase,
                   100.0 * w_.step / n_end, rate, hms((n_end - w_.step) / rate).c_str());
    }
  }
  // The last snapshot may fall on the end of shear (the config allows it), a step the loop
  // above never stands on; anything left unrecorded would be a file short of its schedule.
  if (next_snap < snaps.size() && snaps[next_snap] == w_.step) {
    record(true, false);
    ++next_snap;
  }
  if (next_snap != snaps.size())
    throw std::logic_error("snapshot " + std::to_string(next_snap) + " at step " + std::to_string(snaps[next_snap]) +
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
  RunInfo info{git_revision(), 0.0, s_.compression_end, s_.shear_start};
  check_finite_output(out_);
  write_h5md(o.out_path, w_, out_, info);
  remove_checkpoint(o.out_path);
  if (o.progress) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "shearcell: done, %ld steps in %.1f s (%.2f ns per particle-step), wrote %s\n",
                 w_.step - step0, el, el * 1e9 / std::max(1.0, double(w_.step - step0) * w_.d.n), o.out_path.c_str());
  }
  return kOk;
}

// Checkpoints: io/checkpoint.hpp.
void Simulation::write_checkpoint(const std::string& out) {
  shearcell::write_checkpoint(out, w_, out_, stepper_->integrator_state(), config_hash_, git_revision(), ckpt_);
}

void Simulation::read_checkpoint(const std::string& out, const CheckpointShape& shape) {
  stepper_->restore_integrator(shearcell::read_checkpoint(out, shape, w_, out_, ckpt_));
}

}  // namespace shearcell
