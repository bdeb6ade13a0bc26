title: shearcell kernel config (mirror of docs/config.md)
description: >
  The workflow's copy of the kernel's JSON config keys, so that a misspelt key or an
  out-of-range value in config/*.yaml stops the workflow before any job runs. Defaults are
  the paper's Table II and equal the kernel's own. A default of null means "key absent"
  (the workflow drops null keys before writing a run's config.json); such keys are mutually
  exclusive with another key (gamma_n/e_n, dt/tc_over_dt, shear_revolutions/shear_time).
type: object
additionalProperties: false
definitions:
  species:
    type: object
    additionalProperties: false
    description: one disk species; the first is the reference ("small") one
    properties:
      name: {type: string, description: label, default: species}
      diameter: {type: number, exclusiveMinimum: 0, description: "diameter (m)", default: 7.42e-3}
      weight: {type: number, exclusiveMinimum: 0, description: "weight G (N): bottom friction and m = G/g", default: 0.0036}
      count: {type: integer, minimum: 0, description: "number of disks (ignored when fill.phi is set)", default: 0}
  wall:
    type: object
    additionalProperties: false
    properties:
      radius: {type: number, exclusiveMinimum: 0, description: "ring radius (m); outer: final, after compression"}
      omega: {type: number, description: "angular velocity during shear (s-1), counter-clockwise positive"}
      bump_radius: {type: number, minimum: 0, description: "radius of the glued bumps (m); 0 = smooth ring", default: 0.001}
      bump_spacing: {type: number, exclusiveMinimum: 0, description: "arc length between bump centres (m)", default: 0.005}
      bump_offset: {type: number, description: "bump centre radius minus ring radius (m); 0 puts half of each bump in the gap", default: 0.0}
properties:
  scene: {enum: [couette, particles], description: "the paper's cell, or explicit disks", default: couette}
  seed: {type: integer, minimum: 0, description: "seeds species order and initial velocities", default: 1}
  species:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/species"}
    description: "disk species (Table II: 2511 small of 7.42 mm, 400 large of 8.99 mm)"
    default:
      - {name: small, diameter: 7.42e-3, weight: 0.0036, count: 2511}
      - {name: large, diameter: 8.99e-3, weight: 0.005, count: 400}
  mass_model: {enum: [weight, density], description: "m = G/g (reproduces Table II's t_c, e_n) or m = rho h pi a^2", default: weight}
  density: {type: number, exclusiveMinimum: 0, description: "kg m-3, for mass_model density", default: 1060}
  height: {type: number, exclusiveMinimum: 0, description: "disk height (m), for mass_model density", default: 0.006}
  gravity: {type: number, exclusiveMinimum: 0, description: "g (m s-2)", default: 9.81}
  contact:
    type: object
    additionalProperties: false
    description: contact law (Eqs. 1-6)
    default: {}
    properties:
      normal_law: {enum: [paper, clamp], description: "paper: drop the dissipative part when the total would attract", default: paper}
      k_n: {type: number, exclusiveMinimum: 0, description: "normal stiffness (N m-1), Eq. 1", default: 352.1}
      gamma_n: {type: [number, "null"], minimum: 0, description: "normal damping (kg s-1), Eq. 2; exclusive with e_n", default: 0.19}
      e_n: {type: [number, "null"], exclusiveMinimum: 0, maximum: 1, description: "restitution of a species-0 pair, from which the kernel derives gamma_n; null: use gamma_n", default: null}
      tangential_law: {enum: [regularized, coulomb, spring, none], description: "Eq. 4, Eq. 3, Eq. 5-6, or none", default: regularized}
      gamma_t: {type: number, minimum: 0, description: "tangential damping (kg s-1), Eq. 4", default: 0.15}
      alpha: {type: number, minimum: 0, description: "k_t = alpha k_n (Eq. 5, only with tangential_law spring)", default: 0.5}
      mu_disk: {type: number, minimum: 0, description: "Coulomb coefficient disk-disk", default: 0.44}
      mu_wall: {type: number, minimum: 0, description: "Coulomb coefficient disk-smooth ring", default: 0.44}
      mu_bump: {type: number, minimum: 0, description: "Coulomb coefficient disk-bump", default: 0.44}
  bottom_friction:
    type: object
    additionalProperties: false
    description: bottom friction, Eq. 7
    default: {}
    properties:
      mu: {type: number, minimum: 0, description: "mu_bottom; 0 switches the pass off", default: 0.0}
      v_reg: {type: number, exclusiveMinimum: 0, description: "regularisation speed (m s-1)", default: 1.0e-5}
  walls:
    type: object
    additionalProperties: false
    description: the two rings
    default: {}
    properties:
      inner:
        allOf: [{$ref: "#/definitions/wall"}]
        description: inner ring (rotating in the paper)
        default: {}
        properties:
          radius: {default: 0.1032, description: "radius (m)"}
          omega: {default: 0.1, description: "angular velocity (s-1)"}
      outer:
        allOf: [{$ref: "#/definitions/wall"}]
        description: outer ring (fixed in the paper)
        default: {}
        properties:
          radius: {default: 0.2524, description: "final radius (m)"}
          omega: {default: 0.0, description: "angular velocity (s-1)"}
  fill:
    type: object
    additionalProperties: false
    description: couette fill (triangular lattice in an enlarged annulus)
    default: {}
    properties:
      lattice_spacing: {type: [number, "null"], exclusiveMinimum: 0, description: "lattice spacing a (m); null: the largest diameter", default: null}
      initial_speed: {type: number, minimum: 0, description: "initial speed of every disk (m s-1), random direction", default: 0.01}
      phi: {type: [number, "null"], exclusiveMinimum: 0, exclusiveMaximum: 0.91, description: "target packing fraction (sets the disk count); null: use the species counts", default: null}
      phi_definition: {enum: [paper, geometric], description: "how phi is read (docs/config.md)", default: paper}
  protocol:
    type: object
    additionalProperties: false
    description: compression, relaxation, shear
    default: {}
    properties:
      compression_rate: {type: number, exclusiveMinimum: 0, description: "outer ring speed during compression (m s-1)", default: 0.01}
      relax_time: {type: number, minimum: 0, description: "rest after compression (s)", default: 2}
      shear_revolutions: {type: [number, "null"], exclusiveMinimum: 0, description: "shear length in revolutions of the rotating ring (set by the run's schedule)", default: 2}
      shear_time: {type: [number, "null"], exclusiveMinimum: 0, description: "shear length (s); exclusive with shear_revolutions", default: null}
  numerics:
    type: object
    additionalProperties: false
    description: time step, integrator, neighbour table
    default: {}
    properties:
      dt: {type: [number, "null"], exclusiveMinimum: 0, description: "time step (s); exclusive with tc_over_dt", default: null}
      tc_over_dt: {type: [number, "null"], minimum: 5, description: "dt = t_c / this (t_c of a species-0 pair)", default: 60}
      integrator: {enum: [verlet, gear, euler], description: "velocity Verlet (paper), Gear predictor-corrector, symplectic Euler", default: verlet}
      skin: {type: [number, "null"], exclusiveMinimum: 0, description: "Verlet skin (m); null: 0.1 d_small", default: null}
      near_skin: {type: [number, "null"], exclusiveMinimum: 0, description: "the force pass evaluates the table entries within this gap (m), a list refreshed when a disk moved half of it; null: skin / 40", default: null}
      max_overlap_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, description: "stop (exit 3) beyond this overlap / smaller radius", default: 0.5}
  output:
    type: object
    additionalProperties: false
    description: kernel output (snapshots and contacts are set by the run's schedule)
    default: {}
    properties:
      snapshots:
        type: object
        additionalProperties: false
        description: snapshot schedule, times after the start of shear
        default: {}
        properties:
          start: {type: number, minimum: 0, description: "first snapshot (s after shear start)", default: 62.8}
          interval: {type: number, exclusiveMinimum: 0, description: "snapshot interval (s)", default: 0.2}
          count: {type: integer, minimum: 0, description: "number of snapshots", default: 300}
      contacts: {type: boolean, description: "write the contact list at each snapshot", default: false}
      observables_interval: {type: number, exclusiveMinimum: 0, description: "time-series sampling (s)", default: 0.5}
      checkpoint_interval: {type: number, exclusiveMinimum: 0, description: "checkpoint every this much simulated time (s)", default: 30}
      progress_interval: {type: number, exclusiveMinimum: 0, description: "progress line on stderr every this many wall seconds", default: 10}
      author: {type: string, description: "H5MD author", default: shearcell}
