$schema: "http://json-schema.org/draft-07/schema#"
title: shearcell workflow config (config/paper.yaml, config/smoke.yaml)
description: >
  Every key has a default and a description; unknown keys are refused
  (additionalProperties false) so a typo stops the workflow before any job runs.
type: object
additionalProperties: false
definitions:
  schedule:
    type: object
    additionalProperties: false
    description: how long a run shears and when it writes snapshots
    properties:
      shear_revolutions: {type: number, exclusiveMinimum: 0, description: "revolutions of the rotating ring", default: 2}
      snapshots:
        type: object
        additionalProperties: false
        description: snapshot schedule (s after the start of shear)
        default: {}
        properties:
          start: {type: number, minimum: 0, description: "first snapshot (s)", default: 62.8}
          interval: {type: number, exclusiveMinimum: 0, description: "snapshot interval (s)", default: 0.2}
          count: {type: integer, minimum: 1, description: "number of snapshots", default: 300}
      contacts: {type: boolean, description: "write contacts (needed for fabric, stress, forces)", default: false}
  overrides:
    type: object
    description: >
      kernel keys to change, as dotted paths into the kernel config (e.g. walls.inner.omega);
      null removes a key. Each path must name a key of docs/config.md.
    default: {}
    propertyNames: {pattern: "^[a-z_]+(\\.[a-z_]+)*$"}
  window:
    type: object
    additionalProperties: false
    description: a set of snapshots, by time after the start of shear
    properties:
      start: {type: number, minimum: 0, description: "first snapshot time (s after shear start)", default: 62.8}
      end: {type: [number, "null"], description: "end of the window (s, exclusive); null: up to the last snapshot", default: 122.8}
      spacing: {type: number, exclusiveMinimum: 0, description: "use snapshots this far apart (s); must be a multiple of the run's snapshot interval", default: 0.2}
  run:
    type: object
    additionalProperties: false
    description: a named parameter set that studies start from
    properties:
      schedule: {type: string, description: "name of a schedule", default: short}
      set: {allOf: [{$ref: "#/definitions/overrides"}], description: "kernel keys this named run changes (dotted paths)", default: {}}
  study:
    type: object
    additionalProperties: false
    description: one study of the paper (a figure's runs)
    properties:
      figures: {type: array, items: {type: integer, minimum: 1}, description: "figures drawn from this study (figures/figNN_*.py; any number with a script, beyond the paper's 21 too)", default: []}
      description: {type: string, description: "what the study varies, in words", default: ""}
      from: {type: string, description: "named run (key of runs) whose parameters the study starts from", default: base}
      schedule: {type: [string, "null"], description: "schedule name; null: the named run's", default: null}
      set: {allOf: [{$ref: "#/definitions/overrides"}], description: "kernel keys every point of the study changes (dotted paths)", default: {}}
      seeds: {type: [integer, "null"], minimum: 1, description: "independent runs (kernel seeds) per point; null: the config's seeds", default: null}
      parameter:
        type: object
        additionalProperties: false
        description: "the varied parameter; a study without values is a single-run study"
        default: {}
        properties:
          name: {type: string, description: "dim name in the study file", default: value}
          units: {type: string, description: "CF units", default: "1"}
          long_name: {type: string, description: "long name for axes", default: ""}
          keys: {type: array, items: {type: string}, description: "dotted kernel keys that receive the value", default: []}
          values: {type: array, items: {type: number}, description: "values of the study", default: []}
          cases:
            type: array
            description: "per-value exceptions: extra overrides applied when the value equals `value`"
            default: []
            items:
              type: object
              additionalProperties: false
              properties:
                value: {type: number, description: "the value this case applies to", default: 0}
                set: {allOf: [{$ref: "#/definitions/overrides"}], description: "extra kernel keys for this value (dotted paths)", default: {}}
properties:
  profile: {type: string, description: "name of this config (paper, smoke); written into every reduced file", default: paper}
  seeds: {type: integer, minimum: 1, description: "independent runs (kernel seeds) per study point, for studies that do not set their own (docs/statistics.md)", default: 1}
  preset:
    allOf: [{$ref: "kernel.schema.yaml#/properties/numerics/properties/preset"}]
    description: >
      the numerical setting of every run, by name (the kernel's numerics.preset: its choices and
      what each sets are the kernel schema's x-presets; measured in docs/accuracy.md): fast (the cheapest t_c/dt inside the seed noise), paper (Table II:
      verlet, t_c/dt = 60), converged (verlet, t_c/dt = 200); a numerics key that the kernel
      section or a run's or study's set gives wins; null: the kernel's defaults
    default: null
  seed_offset: {type: integer, minimum: 0, description: "added to every run's kernel seed: a second full run with another offset draws another seed set", default: 0}
  kernel:
    $ref: "kernel.schema.yaml"
    description: "Table II: the kernel config every run starts from (docs/config.md)"
    default: {}
  schedules:
    type: object
    description: "named schedules (short: non-reference runs; long: the reference run)"
    additionalProperties: {$ref: "#/definitions/schedule"}
    default:
      short: {shear_revolutions: 2, snapshots: {start: 62.8, interval: 0.2, count: 300}, contacts: false}
  runs:
    type: object
    description: "named parameter sets (base, reference); a study point whose physics equals a named run's is that run"
    additionalProperties: {$ref: "#/definitions/run"}
    default:
      base: {schedule: short, set: {}}
  studies:
    type: object
    description: "the paper's studies, keyed by the name of their study file"
    additionalProperties: {$ref: "#/definitions/study"}
    default: {}
  reduce:
    type: object
    additionalProperties: false
    description: "averaging windows and bins of the reduction (paper values as defaults)"
    default: {}
    properties:
      kinematics:
        allOf: [{$ref: "#/definitions/window"}]
        description: "snapshots for profiles, rms, pdfs, phi (paper: 300 at 0.2 s in revolution 2)"
        default: {}
      fabric:
        allOf: [{$ref: "#/definitions/window"}]
        description: "snapshots for the fabric tensor (paper: 1500 at 0.2 s, revolutions 2-6)"
        default: {start: 62.8, end: null, spacing: 0.2}
      forces:
        allOf: [{$ref: "#/definitions/window"}]
        description: "snapshots for the force pdf (paper: 600 in one revolution)"
        default: {start: 62.8, end: 122.8, spacing: 0.1}
      steady:
        allOf: [{$ref: "#/definitions/window"}]
        description: "snapshots split into blocks for vt_block (steady-state check)"
        default: {start: 62.8, end: null, spacing: 0.2}
      far_field:
        allOf: [{$ref: "#/definitions/window"}]
        description: "snapshots of vt_mean_far, the profile the far-field check reads (revolutions 2-6 of the reference run)"
        default: {start: 62.8, end: null, spacing: 0.2}
      steady_blocks: {type: integer, minimum: 1, description: "number of blocks for vt_block (the steady checks need each to span a revolution)", default: 4}
      error_blocks: {type: integer, minimum: 2, description: "blocks of the kinematics window for vt_mean_err", default: 10}
      profile_positions: {type: integer, minimum: 2, description: "number of radial positions n' (paper: 50)", default: 50}
      profile_window: {type: number, exclusiveMinimum: 0, description: "radial window width Delta r (m) (paper: 1.5 mm)", default: 1.5e-3}
      pdf_r: {type: array, items: {type: number}, description: "normalised radii of the distributions", default: [1, 4, 10]}
      pdf_width: {type: number, exclusiveMinimum: 0, description: "ring width of the distributions (in d_small)", default: 0.5}
      pdf_bins: {type: integer, minimum: 2, description: "bins of each distribution", default: 60}
      phi_bin: {type: number, exclusiveMinimum: 0, description: "radial bin width of phi(r) (in d_small)", default: 0.05}
      phi_running: {type: number, exclusiveMinimum: 0, description: "running-average width of phi(r) (in d_small)", default: 1.0}
      fabric_rings: {type: array, items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}, description: "normalised radial rings of the fabric histograms", default: [[0, 6.6], [6.6, 13.2], [13.2, 20]]}
      fabric_bins: {type: integer, minimum: 2, description: "angle bins over (-90, 90] degrees: the storage grid; the checks and Fig. 20 regroup it (shearcell_analysis.fabric.rule_bin_width)", default: 36}
      fabric_partners: {enum: [all, disks], description: "contacts counted in the fabric tensor: all (walls and bumps too) or disk-disk only", default: all}
      fabric_reading: {enum: [time_mean_tensor, snapshot_axes, contact_normals], description: "what Fig. 20 histograms (docs/readings.md): the major axis of each disk's time-averaged tensor (the paper's text), of each snapshot's per-disk tensor, or the contact normals themselves", default: time_mean_tensor}
      fabric_weight: {enum: [none, force], description: "each contact's n (x) n counted once, or weighted by its |f_n| (the stress-like tensor)", default: none}
      force_bins: {type: integer, minimum: 2, description: "log bins of p(f/<f>)", default: 40}
      force_range: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2, description: "range of f/<f> for the log bins", default: [1.0e-3, 20]}
      force_tail_from: {type: number, exclusiveMinimum: 0, description: "f/<f> above which the tail is fitted", default: 1.0}
      force_partners: {enum: [disks, all], description: "contacts of p(f/<f>): disk-disk only, or with the ring and bump contacts (docs/readings.md)", default: disks}
      force_r_range: {type: [array, "null"], items: {type: number}, minItems: 2, maxItems: 2, description: "only contacts whose disk lies at lo <= r < hi (null: all disks)", default: null}
      packing_snapshots: {type: integer, minimum: 0, description: "snapshots of the kinematics window at which the sheared packing state (Z, load-bearing fraction, ring loads) is measured; 0: only the compressed state", default: 30}
      stress_snapshot: {type: number, minimum: 0, description: "time (s after shear start) of the Fig. 19 snapshot; the nearest contact snapshot is used", default: 62.8}
  readings:
    type: object
    additionalProperties: false
    description: "runs that test the paper's ambiguous readings outside the studies (workflow/rules/readings.smk)"
    default: {}
    properties:
      jamming:
        type: object
        additionalProperties: false
        description: "the jamming scan (`snakemake jamming`, docs/jammed.md): the reference cell compressed to each geometric phi, for each mu and seed; the mu of `sheared_mu` also sheared, and the smallest phi from which every seed stays load-bearing is the calibrated reference cell"
        default: {}
        properties:
          phi: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 0.9}, minItems: 1, description: "geometric packing fractions", default: [0.8, 0.8025, 0.805, 0.8075, 0.81, 0.8125, 0.815, 0.8175, 0.82, 0.8225, 0.825, 0.8275, 0.83, 0.8325, 0.835, 0.8375, 0.84]}
          mu: {type: array, items: {type: number, minimum: 0}, minItems: 1, description: "friction coefficients (disk-disk, wall, bump alike)", default: [0.44, 0.0]}
          seeds: {type: integer, minimum: 1, description: "seeds per (mu, phi): kernel seeds seed + seed_offset + k", default: 3}
          sheared_mu: {type: array, items: {type: number, minimum: 0}, description: "the mu whose runs are also sheared (the others end after relaxation)", default: [0.44]}
          calibrate_mu: {type: number, minimum: 0, description: "the mu whose sheared scan sets the calibrated reference cell (the paper's)", default: 0.44}
          shear:
            type: object
            additionalProperties: false
            description: "how the sheared runs are sheared and sampled: through revolution 2, a snapshot every 2 s"
            default: {}
            properties:
              revolutions: {type: number, exclusiveMinimum: 0, description: "revolutions of shear", default: 2}
              snapshots:
                type: object
                additionalProperties: false
                description: "the snapshots measured: start, interval, count"
                default: {}
                properties:
                  start: {type: number, minimum: 0, description: "s after the start of shear", default: 62.8}
                  interval: {type: number, exclusiveMinimum: 0, description: "s between snapshots", default: 2.0}
                  count: {type: integer, minimum: 1, description: "snapshots", default: 32}
          criterion:
            type: object
            additionalProperties: false
            description: "what a packing state must reach to be load-bearing (docs/jammed.md, the rule)"
            default: {}
            properties:
              r_min: {type: number, minimum: 0, description: "r = (r' - R_in)/d_small from which a disk is outside the shear zone", default: 6.6}
              load_fraction: {type: number, minimum: 0, maximum: 1, description: "least fraction of the disks outside the shear zone that carry load", default: 0.9}
              z_backbone: {type: number, minimum: 0, description: "least mean contacts of those load-bearing disks (with load-bearing disks and walls)", default: 3.0}
              load_outer: {type: number, minimum: 0, description: "least load on the outer ring, k_n sum(delta) per unit ring length (N/m)", default: 1.0e-3}
      preparations:
        type: object
        additionalProperties: false
        description: "candidate preparations of the reference cell (`snakemake preparations`, docs/jammed.md): the reference run with each candidate's kernel keys, sheared and measured as the jamming scan"
        default: {}
        properties:
          seeds: {type: integer, minimum: 1, description: "seeds per candidate", default: 3}
          candidates:
            type: object
            description: "name -> {description, set: {dotted kernel key: value}}; the reference run itself is the candidate with an empty set"
            additionalProperties:
              type: object
              additionalProperties: false
              required: [description]
              properties:
                description: {type: string, description: "what the candidate changes, in words", default: ""}
                set: {type: object, description: "kernel keys (dotted paths) and their values", default: {}}
            default:
              literal: {description: "the paper's protocol as we read it (Table II, compression at 0.01 m/s, 2 s at rest)", set: {}}
              static_friction_spring: {description: "Eq. 5 springs (alpha = 0.5, the paper's value) while the packing forms, Eq. 4 for the shear", set: {protocol.preparation_tangential_law: spring, contact.alpha: 0.5}}
              static_friction_coulomb: {description: "Eq. 3 full Coulomb friction while the packing forms, Eq. 4 for the shear", set: {protocol.preparation_tangential_law: coulomb}}
              compression_slow: {description: "the outer ring moving in ten times slower, 0.001 m/s", set: {protocol.compression_rate: 0.001}}
              compression_stepped: {description: "compress, relax, compress: four strokes with 2 s at rest after each", set: {protocol.compression_steps: 4, protocol.compression_pause: 2.0}}
              wheel_turning: {description: "the wheel already turning while the outer ring moves in", set: {protocol.rotate_in_preparation: true}}
              lattice_wide: {description: "the initial lattice spacing a = 1.5 d_large, from which the paper 'found no more indication of the initial regularity'", set: {fill.lattice_spacing: 0.013485}}
  figures:
    type: object
    additionalProperties: false
    description: "per-figure options passed to figures/figNN_*.py"
    default: {}
    properties:
      fig16_phi: {type: array, items: {type: number}, description: "the three phi values of Fig. 16", default: [0.793, 0.811, 0.824]}
  resources:
    type: object
    additionalProperties: false
    description: "resources per job"
    default: {}
    properties:
      simulate_mem_mb: {type: integer, minimum: 1, description: "memory of a simulation (MB)", default: 2000}
      simulate_runtime_min: {type: object, additionalProperties: {type: integer}, description: "runtime (minutes) per schedule name", default: {short: 120, long: 480}}
      reduce_mem_mb: {type: integer, minimum: 1, description: "memory of a reduction (MB)", default: 4000}
  movies:
    type: object
    additionalProperties: false
    description: "the movies target: results/movies/<name>.mp4 (docs/viewing.md)"
    default: {}
    properties:
      runs:
        type: array
        description: >
          what to film: a single-run study (reference, reversed, outer, base) or study=value
          (mu=0.05), or an object {run, name, and any key below} to set that movie's own options
        items:
          oneOf:
            - {type: string, pattern: "^[A-Za-z0-9_]+(=[-+0-9.eE]+)?$"}
            - type: object
              additionalProperties: false
              description: "one movie with its own options; a key left null takes the movies setting"
              properties:
                run: {type: string, pattern: "^[A-Za-z0-9_]+(=[-+0-9.eE]+)?$", description: "as a string entry", default: reference}
                name: {type: ["string", "null"], pattern: "^[A-Za-z0-9_.+-]+$", description: "file name; null: run with = as -", default: null}
                field: {enum: [vt, spin, stress, null], description: "as movies.field", default: null}
                chains: {type: ["boolean", "null"], description: "as movies.chains", default: null}
                every: {type: ["integer", "null"], minimum: 1, description: "as movies.every", default: null}
                start: {type: ["number", "null"], description: "as movies.start", default: null}
                end: {type: ["number", "null"], description: "as movies.end", default: null}
                max_frames: {type: ["integer", "null"], minimum: 1, description: "as movies.max_frames", default: null}
                fps: {type: ["number", "null"], exclusiveMinimum: 0, description: "as movies.fps", default: null}
                size: {type: ["integer", "null"], minimum: 64, description: "as movies.size", default: null}
                crf: {type: ["integer", "null"], minimum: 0, maximum: 51, description: "as movies.crf", default: null}
                vmin: {type: ["number", "null"], description: "as movies.vmin", default: null}
                vmax: {type: ["number", "null"], description: "as movies.vmax", default: null}
        default: [reference, reversed]
      field: {enum: [vt, spin, stress], description: "disk colour: v_t/(omega R), spin s, or per-disk normal stress (needs contacts)", default: vt}
      chains: {type: boolean, description: "draw the force-chain network (contacts with f_n > <f_n>; needs contacts)", default: true}
      every: {type: integer, minimum: 1, description: "film every k-th snapshot", default: 2}
      start: {type: [number, "null"], description: "first snapshot (s after shear start); null: the first", default: null}
      end: {type: [number, "null"], description: "last snapshot (s after shear start); null: the last", default: null}
      max_frames: {type: [integer, "null"], minimum: 1, description: "at most this many frames; null: no limit", default: null}
      fps: {type: number, exclusiveMinimum: 0, description: "frames per second of the MP4", default: 25}
      size: {type: integer, minimum: 64, description: "frame height in pixels (the width adds the colour bar)", default: 720}
      crf: {type: integer, minimum: 0, maximum: 51, description: "x264 constant rate factor (lower: better and larger)", default: 23}
      vmin: {type: [number, "null"], description: "lower end of the colour scale; null: the field's own", default: null}
      vmax: {type: [number, "null"], description: "upper end of the colour scale; null: the field's own (stress: 99th percentile)", default: null}
      runtime_min: {type: integer, minimum: 1, description: "runtime of a movie job (minutes, for SLURM)", default: 120}
  scenes:
    type: object
    additionalProperties: false
    description: "runs of the kernel's scenes other than the paper's cell (workflow/rules/scenes.smk)"
    default: {}
    properties:
      cooling:
        type: object
        additionalProperties: false
        description: "a granular gas cooling freely between the rings (`snakemake cooling`, docs/model.md): the kernel config `config`, `seeds` seeds, its mean kinetic energy against Haff's law"
        default: {}
        properties:
          config: {type: string, description: "the kernel config of the gas (scene cooling; one disk size, no friction, for Haff's formula)", default: "examples/cooling.json"}
          seeds: {type: integer, minimum: 1, description: "independent runs: kernel seeds 1 + seed_offset ... seeds + seed_offset", default: 3}
  kernel_bin:
    type: string
    description: >
      the kernel executable. The default is built by the workflow's build rule; any other
      path is used as it is (tests/fake_kernel.py stands in for it in the workflow tests)
    default: build/bin/shearcell
  tradeoff_config:
    type: string
    description: >
      the speed/accuracy sweep's own config, read by the `tradeoff` target
      (workflow/rules/tradeoff.smk, docs/accuracy.md); config/tradeoff_smoke.yaml is its small variant
    default: config/tradeoff.yaml
