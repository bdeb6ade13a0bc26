# Every study of Schöllmann, PRE 59, 889 (1999), as data. Keys and defaults:
# workflow/schemas/config.schema.yaml (kernel keys: docs/config.md).
#
# A run is the kernel config that a study point resolves to; its id is the first 12 hex digits
# of the sha1 of that config as canonical JSON, so equal parameters are one run (e.g. the base
# run serves mu = 0.44 and alpha = 0 too). A study point whose physics (everything but the
# schedule) equals a named run's is served by that run: mu_bottom = 2e-5 and phi = 0.811 use
# the reference run, whose first two revolutions are the same trajectory as a short run's.
profile: paper

# Seeds (docs/statistics.md): every study point is an ensemble of `seeds` runs that differ only
# in the kernel seed (species order on the lattice, initial velocities), seeds kernel.seed +
# seed_offset + k; a study may set its own `seeds`. A second full run with another seed_offset
# (e.g. --config seed_offset=100) draws another seed set.
# 8 seeds per 2-revolution point, 6 for the 6-revolution reference and reversed runs (which
# average 5 revolutions), chosen by python3 -m paper_checks.stability: how many claims two full
# runs would judge differently at each seed count is in docs/statistics.md §5.
seeds: 8
seed_offset: 0

# The numerical setting by name (docs/accuracy.md): paper is Table II's, velocity Verlet at
# t_c/dt = 60; --config preset=fast or preset=converged selects another for every run.
preset: paper

# Table II. The default fill.phi = 0.811 with the "paper" definition gives Table II's 2911
# disks and makes the phi study's 0.811 point the reference run itself.
kernel:
  seed: 1
  species:
    - {name: small, diameter: 7.42e-3, weight: 0.0036, count: 2511}
    - {name: large, diameter: 8.99e-3, weight: 0.005, count: 400}
  mass_model: weight          # m = G/g: the only reading that gives Table II's t_c and e_n
  contact:
    normal_law: paper
    k_n: 352.1
    gamma_n: 0.19
    tangential_law: regularized   # Eq. 4: every main result
    gamma_t: 0.15
    alpha: 0.0                # k_t = 0 in the main runs (unused by Eq. 4)
    mu_disk: 0.44
    mu_wall: 0.44
    mu_bump: 0.44
  bottom_friction: {mu: 0.0, v_reg: 1.0e-5}
  walls:
    inner: {radius: 0.1032, omega: 0.1, bump_radius: 0.001, bump_spacing: 0.005, bump_offset: 0.0}
    outer: {radius: 0.2524, omega: 0.0, bump_radius: 0.001, bump_spacing: 0.005, bump_offset: 0.0}
  fill: {initial_speed: 0.01, phi: 0.811, phi_definition: paper}
  protocol: {compression_rate: 0.01, relax_time: 2}

schedules:
  # Non-reference runs: 2 revolutions, the first is transient; kinematics from the second.
  short: {shear_revolutions: 2, snapshots: {start: 62.8, interval: 0.2, count: 300}, contacts: false}
  # The reference run: 3000 snapshots at 0.1 s from the end of revolution 1 (5.8 revolutions),
  # contacts on: kinematics use every other of the first 600, the fabric every other of all
  # (1500 at 0.2 s, revolutions 2-6), the forces the first 600 (one revolution).
  long: {shear_revolutions: 6, snapshots: {start: 62.8, interval: 0.1, count: 3000}, contacts: true}

runs:
  base: {schedule: short, set: {}}                                 # Figs. 4-7: Eq. 4, mu_bottom = 0
  reference: {schedule: long, set: {bottom_friction.mu: 2.0e-5}}   # Fig. 9 on: mu_bottom = 2e-5

studies:
  base:
    figures: [4]
    description: "Eq. 4, mu_bottom = 0 (simulation vs experiment; the experiment is not in the text)"
    from: base
  mu:
    figures: [5]
    description: "Coulomb coefficient of disk-disk and disk-wall (and bump) contacts; base case"
    from: base
    parameter:
      name: mu
      units: "1"
      long_name: "friction coefficient mu"
      keys: [contact.mu_disk, contact.mu_wall, contact.mu_bump]
      values: [1.0, 0.44, 0.2, 0.05]
  e_n:
    figures: [6]
    description: >
      restitution coefficient; gamma_n is derived by the kernel from contact.e_n for every
      value, 0.3 included (so e_n = 0.3 is its own run: Table II's gamma_n = 0.19 gives 0.28)
    from: base
    set: {contact.gamma_n: null}
    parameter:
      name: e_n
      units: "1"
      long_name: "normal restitution coefficient e_n"
      keys: [contact.e_n]
      values: [0.2, 0.3, 0.6, 0.8]
  alpha:
    figures: [7]
    description: >
      Eq. 5 tangential springs, k_t = alpha k_n. The paper's alpha values are lost in the OCR;
      these are our choice. alpha = 0 is the main runs' Eq. 4 law with k_t = 0 (the base run),
      since Eq. 5 with k_t = 0 would have no tangential force at all.
    from: base
    set: {contact.tangential_law: spring}
    parameter:
      name: alpha
      units: "1"
      long_name: "tangential stiffness ratio alpha = k_t / k_n"
      keys: [contact.alpha]
      values: [0.0, 0.1, 0.5, 1.0]
      cases:
        - {value: 0.0, set: {contact.tangential_law: regularized}}
  mu_bottom:
    figures: [8]
    description: "bottom friction (OCR: 1e-4 and two smaller values, likely 1e-5 and 1e-6); 2e-5 is the reference run"
    from: base
    parameter:
      name: mu_bottom
      units: "1"
      long_name: "bottom friction coefficient mu_bottom"
      keys: [bottom_friction.mu]
      values: [0.0, 1.0e-6, 1.0e-5, 2.0e-5, 1.0e-4]
  reference:
    figures: [1, 2, 3, 9, 10, 11, 12, 13, 14, 17, 19, 20, 21]
    description: "the reference run (mu_bottom = 2e-5), 6 revolutions with contacts"
    from: reference
    seeds: 6
  phi:
    figures: [15, 16]
    description: "packing fraction (paper definition: disk count scaled from 2911 at 0.811); mu_bottom = 2e-5"
    from: reference
    schedule: short
    parameter:
      name: phi
      units: "1"
      long_name: "volume fraction phi (paper definition)"
      keys: [fill.phi]
      values: [0.784, 0.793, 0.811, 0.824, 0.834]
  outer:
    figures: [18]
    description: "outer ring rotating at 0.1 s-1, inner ring at rest; mu_bottom = 2e-5"
    from: reference
    schedule: short
    set: {walls.inner.omega: 0.0, walls.outer.omega: 0.1}
  reversed:
    figures: [20]
    description: "inner ring turning clockwise (Fig. 20d), reference otherwise, 6 revolutions with contacts"
    from: reference
    seeds: 6
    set: {walls.inner.omega: -0.1}

# The paper's averaging (Sec. III-V); times are after the start of shear.
reduce:
  kinematics: {start: 62.8, end: 122.8, spacing: 0.2}
  fabric: {start: 62.8, end: null, spacing: 0.2}
  forces: {start: 62.8, end: 122.8, spacing: 0.1}
  steady: {start: 62.8, end: null, spacing: 0.2}
  # vt_mean_far: v_t over every revolution after the first, i.e. revolutions 2-6 (1500
  # snapshots) of the reference run, for its far field; = vt_mean for 2-revolution runs
  far_field: {start: 62.8, end: null, spacing: 0.2}
  # vt_block: the steady window cut into blocks of at least one revolution each (the steady
  # checks refuse shorter ones): the reference run's 300 s after the first revolution in four
  # blocks of 75 s (1.19 revolutions); a 2-revolution run's blocks are shorter and its steady
  # checks NOT COMPUTABLE
  steady_blocks: 4
  error_blocks: 10
  profile_positions: 50
  profile_window: 1.5e-3
  pdf_r: [1, 4, 10]
  pdf_width: 0.5
  fabric_rings: [[0, 6.6], [6.6, 13.2], [13.2, 20]]

figures:
  fig16_phi: [0.793, 0.811, 0.824]
