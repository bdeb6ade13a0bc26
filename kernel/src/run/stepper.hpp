// One time step, specialised once per run: the integrator, the normal and tangential laws
// and the bottom friction are template parameters, chosen by make_stepper before the time
// loop. A virtual call happens per batch of steps, never per contact.
#pragma once
#include <memory>
#include <vector>

#include "world/scene.hpp"
#include "world/world.hpp"

namespace shearcell {

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Forces at t = 0 (building the first table) and integrator start-up.
  virtual void init(World& w, const Schedule& s) = 0;
  // n steps without recording.
  virtual void steps(World& w, const Schedule& s, long n) = 0;
  // The same n steps as steps(), without their checks (overlap bound, finiteness): the
  // essential step the bench calls its floor. Returns the seconds (steady clock) spent in the
  // neighbour search's rebuilds and refreshes, which the floor leaves out of its time.
  virtual double floor_steps(World& w, const Schedule& s, long n) = 0;
  // One step whose forces are recorded; `between` runs after the forces, before the
  // positions move on, so it sees positions and velocities of one instant.
  template <class F>
  void recorded_step(World& w, const Schedule& s, Recorder& rec, F&& between) {
    begin_recorded(w, s, rec);
    between();
    finish_recorded(w);
  }
  virtual void begin_recorded(World& w, const Schedule& s, Recorder& rec) = 0;
  virtual void finish_recorded(World& w) = 0;
  // Full-step velocities of disk i at the current instant.
  virtual double out_vx(const World& w, std::size_t i) const = 0;
  virtual double out_vy(const World& w, std::size_t i) const = 0;
  virtual double out_w(const World& w, std::size_t i) const = 0;
  virtual std::vector<double> integrator_state() const = 0;
  virtual void restore_integrator(const std::vector<double>& s) = 0;
};

std::unique_ptr<Stepper> make_stepper(const Config& c);

// Thrown when a step goes unstable (NaN, or an overlap beyond the set bound).
struct UnstableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace shearcell
