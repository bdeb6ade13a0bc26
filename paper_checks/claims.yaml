# The claims of S. Schöllmann, "Simulation of a two-dimensional shear cell", PRE 59, 889 (1999),
# as checks against our reduced data. `claim` is the number in shared/paper/DIGEST.md §5
# ("experiment" for the experimental values the text states). Each entry names a quantity
# function (paper_checks/quantities/) and a relation (paper_checks/relations.py); values are
# computed from results/, never typed in. A claim we do not reproduce FAILs: tolerances change
# only with a reason written in tolerance_reason, never to make a check pass.
#
# Bands in r (units of d_small from the inner ring): the shear zone is r ∈ [0, 4] (the paper:
# r = 4 is "near to the outer border of the shearing zone"), the outer region r ≥ 8.

defaults:
  n_sigma: 2
  n_sigma_reason: >-
    Each measured number x with standard error σ (the spread between seeds combined with the
    time blocks of each run; one seed: time blocks only) stands for the interval x ± 2σ. A
    claim PASSES when it holds over the whole interval, FAILS when it holds nowhere in it, and
    is INCONCLUSIVE when the interval straddles its bound (paper_checks/README.md). With a
    normal error of known size, a claim whose true value sits on the far side of its bound is then called
    PASS (or FAIL) wrongly at most 2.3% of the time; one σ would allow 16%. The interval never
    widens a tolerance: it decides only whether the data can tell. Relations on quantities
    without an error estimate judge the central value.

claims:

  # ---- 1. Table II is self-consistent --------------------------------------------------------
  - id: table2_contact_time
    claim: 1
    figure: Table II
    paper: "Contact duration t_c = 2.4×10⁻³ s (k_n = 352.1 N/m, γ_n = 0.19 kg/s)"
    quantity: {name: derived_contact, args: {key: t_c, study: reference, pair: small-small}}
    relation: {type: close, value: 2.4e-3, rel_tol: 0.05}
    tolerance_reason: >-
      The table gives two figures (±2%). Masses m = G/g give 2.45 ms for two small disks, masses
      ρ·h·πa² give 2.18 ms (−9%): 5% accepts the rounding and the G/g reading and rejects the
      density reading.
    note: "Table II's t_c follows from k_n and γ_n only with m = G/g (DIGEST §2); the run's own derived value is tested."

  - id: table2_restitution
    claim: 1
    figure: Table II
    paper: "Restitution coefficient e_n = 0.3"
    quantity: {name: derived_contact, args: {key: e_n, study: reference, pair: small-small}}
    relation: {type: close, value: 0.3, abs_tol: 0.05}
    tolerance_reason: >-
      One significant figure: 0.25 … 0.35 all print as 0.3. G/g masses give 0.28, ρ·h masses 0.22
      (rejected).

  - id: table2_contact_time_collision
    claim: 1
    figure: Table II
    paper: "t_c = π/ω … Note that t_c and e_n are strictly valid for small η only, since we use the condition f_ij · n_ij > 0 to determine when a contact ends."
    quantity: {name: derived_contact, args: {key: t_c_exact, study: reference, pair: small-small}}
    relation: {type: close, value: 2.4e-3, rel_tol: 0.05}
    tolerance_reason: "As table2_contact_time."
    note: "t_c_exact is the kernel's integrated head-on collision under the paper's normal law (dissipation dropped where the total force would attract), not the small-η formula."

  - id: table2_restitution_collision
    claim: 1
    figure: Table II
    paper: "e_n = exp(−η π/ω) = 0.3 … strictly valid for small η only"
    quantity: {name: derived_contact, args: {key: e_n_exact, study: reference, pair: small-small}}
    relation: {type: close, value: 0.3, abs_tol: 0.05}
    tolerance_reason: "As table2_restitution."
    note: "The restitution a head-on collision actually has under the paper's contact law; Table II's 0.3 is the formula. A FAIL here is the paper's own small-η caveat made a number."

  - id: table2_time_step
    claim: 1
    figure: Table II
    paper: "Time discretization t_MD = 4×10⁻⁵ s (t_c / t_MD = 60)"
    quantity: {name: time_step, args: {study: reference}}
    relation: {type: close, value: 4.0e-5, rel_tol: 0.05}
    tolerance_reason: >-
      dt = t_c / 60 = 4.08e-5 s with t_c = 2.45 ms; the table rounds to one figure. 5% as for t_c.

  # ---- 2. Bottom friction stops a lone disk -----------------------------------------------
  - id: bottom_friction_stop_paper
    claim: 2
    figure: Sec. IV C
    paper: "Such a friction would have to act about 50 s to stop a disk with an initial velocity of 0.01 m/s (μ_bottom = 2×10⁻⁵)"
    quantity: {name: stopping_time, args: {path: checks/bottom_stop/run.h5}}
    relation: {type: close, value: 50.0, rel_tol: 0.1}
    tolerance_reason: "'About 50 s' is a one-figure statement: 45 … 55 s."
    note: "One-disk particles scene run by workflow/rules/checks.smk; stopping time = zero of a line fitted to |v|(t) between 0.9 and 0.1 v0."

  - id: bottom_friction_stop_analytic
    claim: 2
    figure: Sec. IV C
    paper: "Eq. 7 decelerates at μ_bottom g: 0.01 m/s stops in v0 / (μ_bottom g) = 51 s"
    quantity: {name: stopping_time, args: {path: checks/bottom_stop/run.h5, against: analytic}}
    relation: {type: close, value: 1.0, rel_tol: 0.02}
    tolerance_reason: >-
      Ratio of our stopping time to v0 / (μ_bottom g) from the run's own config. A constant
      deceleration is exact for Eq. 7 above v_reg; 2% allows the 0.5 s snapshot spacing (1%) and
      the regularisation below v_reg = 1e-5 m/s.

  # ---- 3. Shear zone, sliding at the wall, exponential decay, noise outside ------------------
  - id: base_wall_sliding
    claim: 3
    figure: "4"
    paper: "Note that v_t < 1 close to the inner wall, indicating that an essential portion of the particles at the shear wall are sliding."
    quantity: {name: vt_max_near_wall, args: {src: {study: base}, r_max: 1.0}}
    relation: {type: at_most, bound: 1.0, strict: true}
    tolerance_reason: "v_t = 1 is the wall's own speed; the paper states only '< 1', so the bound is 1."

  - id: reference_shear_zone_exponential
    claim: 3
    figure: 9b
    paper: "The distribution of tangential velocity of the disks shows an exponential decrease within the shear zone."
    quantity: {name: vt_log_fit, args: {src: {study: reference}, r_range: [0.5, 4.0], what: r2}}
    relation: {type: at_least, bound: 0.9}
    tolerance_reason: >-
      R² of a straight line fitted to ln v_t over the shear zone: 1 for a pure exponential. 0.9
      leaves room for the layering wiggles of a semilog profile; a profile with a plateau or a
      kink spanning a decade falls below it.

  - id: reference_shear_zone_decreasing
    claim: 3
    figure: 9b
    paper: "A strong decay of v_t from the inner ring outwards"
    quantity: {name: vt_log_fit, args: {src: {study: reference}, r_range: [0.5, 4.0], what: slope}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: >-
      The sign of the fitted log-slope. (Until the three-valued verdicts this claim used
      n_sigma 0, so that an error could not widen the bound into a pass; the interval now
      decides a slope within 2 σ of 0 as INCONCLUSIVE, so the default applies.)

  - id: reference_far_field_noise
    claim: 3
    figure: 9b
    paper: "In the outer region v_t is comparable to the noise level (the semilog plots' far-field points lie at 10⁻⁴ … 10⁻⁵)"
    quantity: {name: vt_far_field_level, args: {src: {study: reference}, r_range: [10.0, 18.0], var: vt_mean_far}}
    relation: {type: at_most, bound: 1.0e-4}
    tolerance_reason: >-
      The upper end of the far-field level the digest reads off Figs. 5, 8, 9b (the OCR gives no
      number); median |v_t| over r ∈ [10, 18], with the standard error of that median. The
      profile is vt_mean_far: revolutions 2-6 (1500 snapshots, as the paper's fabric average),
      since revolution 2 alone leaves the far field's ~1e-4 in its own noise (issue #9).
    note: "The 10⁻⁴ … 10⁻⁵ is read from the plots' log axes in DIGEST §5.3, not stated in the text."

  # ---- 4. Friction coefficient μ ------------------------------------------------------------
  - id: mu_profiles_cross
    claim: 4
    figure: "5"
    paper: "A higher friction coefficient μ leads to a larger tangential velocity in the shearing zone but to smaller velocities outside … the curves in Fig. 5 cross at r = 6."
    quantity: {name: vt_crossing_pair, args: {a: {study: mu, select: {mu: 1.0}}, b: {study: mu, select: {mu: 0.05}}}}
    relation: {type: crossing, value: 6.0, tol: 2.0, x_range: [0.0, 15.0]}
    tolerance_reason: >-
      The paper gives r = 6 with no error. The profiles meet at a shallow angle and are sampled
      every ~0.4 d, so where two noisy curves cross is uncertain by a layer or two: ±2 d. Only
      points where the two differ by more than 2 σ are sure of their sign; the others may be
      noise and count either way (relations.crossing).

  - id: mu_shear_zone_order
    claim: 4
    figure: "5"
    paper: "A higher friction coefficient μ leads to a larger tangential velocity in the shearing zone"
    quantity: {name: vt_study_series, args: {study: mu, r_range: [0.0, 4.0]}}
    relation: {type: ordered, order: increasing}
    tolerance_reason: "An ordering with no size given: central band means decide, errors are reported."

  - id: mu_outside_order
    claim: 4
    figure: "5"
    paper: "… but to smaller velocities outside"
    quantity: {name: vt_study_series, args: {study: mu, r_range: [8.0, 14.0]}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "An ordering with no size given: central band means decide, errors are reported."

  - id: mu_low_still_shears
    claim: 4
    figure: "5"
    paper: "Note that even with very low Coulomb friction (μ = 0.05) a considerable shearing of the granulate takes place mostly due to the rough surface of the inner ring."
    quantity: {name: vt_band, args: {src: {study: mu, select: {mu: 0.05}}, r_range: [0.0, 1.0]}}
    relation: {type: at_least, bound: 0.1}
    tolerance_reason: >-
      'Considerable' is not quantified; we read it as a first layer moving at ≥ 10% of the wall
      speed, a decade above a granulate the wheel merely slides past.

  # ---- 5. Restitution coefficient e_n -------------------------------------------------------
  - id: e_n_weak_influence
    claim: 5
    figure: "6"
    paper: "A weak dependence of the tangential velocity profile on the restitution coefficient e_n is found but no clear tendency"
    quantity: {name: vt_study_spread, args: {study: e_n, r_range: [0.0, 4.0], values: [0.2, 0.6, 0.8]}}
    relation: {type: at_most, bound: 0.2}
    tolerance_reason: "'Weak': the shear-zone band means of Fig. 6's e_n runs within ±10% of their mean, i.e. a spread ≤ 20%."
    note: "Fig. 6 shows e_n = 0.2, 0.6, 0.8; the study's e_n = 0.3 run is left out of the paper's comparison."

  - id: e_n_02_08_alike
    claim: 5
    figure: "6"
    paper: "The data for e_n = 0.2 and e_n = 0.8 are almost indistinguishable"
    quantity: {name: vt_study_spread, args: {study: e_n, r_range: [0.0, 4.0], values: [0.2, 0.8]}}
    relation: {type: at_most, bound: 0.05}
    tolerance_reason: "'Almost indistinguishable' on a linear plot: band means within 5% of each other."

  - id: e_n_06_higher
    claim: 5
    figure: "6"
    paper: "… whereas the results for e_n = 0.6 show slightly larger tangential velocities"
    quantity: {name: vt_difference, args: {a: {study: e_n, select: {e_n: 0.6}}, b: [{study: e_n, select: {e_n: 0.2}}, {study: e_n, select: {e_n: 0.8}}], r_range: [0.0, 4.0]}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: >-
      A sign with no size ('slightly'): v_t(0.6) minus the larger of v_t(0.2), v_t(0.8) in the
      shear zone must be positive. (n_sigma was 0 while an error widened the bound; an equal
      profile is now INCONCLUSIVE, not PASS, so the default applies.)

  # ---- 6. Tangential springs α --------------------------------------------------------------
  - id: alpha_shear_zone_unchanged
    claim: 6
    figure: "7"
    paper: "A different strength of the tangential spring k_t in Eq. (5) does not influence the shear zone"
    quantity: {name: vt_study_spread, args: {study: alpha, r_range: [0.0, 4.0]}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'Does not influence' is stronger than e_n's 'weak': shear-zone band means within ±5% (spread ≤ 10%)."
    note: "The α values of Fig. 7 are lost in the OCR (DIGEST §4); the study's own α values are used."

  - id: alpha_profile_max_difference
    claim: 6
    figure: "7"
    paper: "Since even different values for α do not produce remarkably different tangential velocities, we will use α = 0"
    quantity: {name: vt_study_max_difference, args: {study: alpha, r_range: [0.0, 10.0]}}
    relation: {type: at_most, bound: 0.05}
    tolerance_reason: "No two α runs differ by more than 5% of the wall speed at any r ≤ 10 ('a very small effect in the outer region' is far below that)."

  # ---- 7. Bottom friction μ_bottom ----------------------------------------------------------
  - id: mu_bottom_reduces_vt
    claim: 7
    figure: "8"
    paper: "Only a rather small value of the friction coefficient μ_bottom suffices to reduce the tangential velocities essentially (μ_bottom = 10⁻⁴)"
    quantity: {name: vt_ratio, args: {num: {study: mu_bottom, select: {mu_bottom: 1.0e-4}}, den: {study: mu_bottom, select: {mu_bottom: 0.0}}, r_range: [2.0, 8.0]}}
    relation: {type: at_most, bound: 0.5}
    tolerance_reason: "'Essentially' read as at least a factor 2 below the μ_bottom = 0 base run, in r ∈ [2, 8] where Fig. 8's curves separate."

  - id: mu_bottom_order
    claim: 7
    figure: "8"
    paper: "Including such friction … should reduce the tangential velocities of the disks"
    quantity: {name: vt_study_series, args: {study: mu_bottom, r_range: [1.0, 10.0], values: [1.0e-6, 1.0e-5, 1.0e-4]}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "An ordering with no size given: more bottom friction, less v_t, over Fig. 8's three values; central values decide."
    note: "The two smaller μ_bottom of Fig. 8 are unreadable in the OCR (likely 10⁻⁵, 10⁻⁶); the study's own values are used."

  # ---- 8. Spin oscillates in sign ----------------------------------------------------------
  - id: spin_sign_oscillation
    claim: 8
    figure: "10"
    paper: "Between the inner wheel and r ≈ 4 the spin s oscillates between negative and positive values"
    quantity: {name: spin_profile, args: {src: {study: reference}}}
    relation: {type: sign_changes, min_count: 2, x_range: [0.0, 4.5], min_abs: 0.01}
    tolerance_reason: >-
      'Oscillates' needs at least two sign changes; '≈ 4' taken as 4.5. A change counts only
      between points with |s| > 0.01 (1% of rolling on the wheel), far below Fig. 10's ±0.4
      scale, so noise about zero is not counted.
    note: "Sign convention s = −ω_z d_small / (2 ω_in R_in) (docs/data-format.md §2); a sign change count does not depend on it."

  - id: spin_amplitude_decreasing
    claim: 8
    figure: "10"
    paper: "… the rotation sense of the disk changes and the magnitude decreases with increasing r"
    quantity: {name: spin_lobe_amplitudes, args: {src: {study: reference}, r_range: [0.0, 6.0], min_abs: 0.01}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "The peak |s| of each lobe of one sign, from the wheel outwards, must fall; central values decide."

  # ---- 9. Fluctuations and distributions ---------------------------------------------------
  - id: rms_steep_then_slow
    claim: 9
    figure: "12"
    paper: "A steep decrease within the shear zone can be found whereas the decrease more outside is much slower."
    quantity: {name: rms_slope_ratio, args: {src: {study: reference}, inner: [0.5, 4.0], outer: [6.0, 18.0], scale: linear}}
    relation: {type: at_least, bound: 2.0}
    tolerance_reason: >-
      'Much slower': the slope of rms(v_t) in the shear zone at least twice that outside, read as
      Fig. 12 draws it (linear axes, 0 ... 0.3): a uniform decrease across the gap gives 1 and fails.
      The earlier reading compared slopes of ln rms, i.e. asked for a kink on a semilog plot, which
      the paper neither draws nor states (docs/workflow.md, Readings: log-slope ratio 1.5 for the
      reference, 0.9-3.5 over the other runs; linear ratio 10.6 and 4.8-15).
    note: "Reading: Fig. 12 is drawn on linear axes (docs/workflow.md, Readings of the paper, tested); the log-slope reading is rms_slope_ratio with scale: log."

  - id: rms_exceeds_mean_outside
    claim: 9
    figure: "12"
    paper: "The fluctuations of the tangential velocity are comparable to the v_t in the shear zone, but they are larger than v_t in the outer area."
    quantity: {name: rms_over_mean, args: {src: {study: reference}, r_range: [8.0, 18.0]}}
    relation: {type: at_least, bound: 1.0, strict: true}
    tolerance_reason: "'Larger than': median of rms(v_t) / |v_t| over the outer area above 1."

  - id: rms_comparable_in_shear_zone
    claim: 9
    figure: "12"
    paper: "The fluctuations of the tangential velocity are comparable to the v_t in the shear zone"
    quantity: {name: rms_over_mean, args: {src: {study: reference}, r_range: [0.5, 3.0]}}
    relation: {type: within, lo: 0.33, hi: 3.0}
    tolerance_reason: "'Comparable': the same order of magnitude, rms / v_t within a factor 3 either way."

  - id: pdf_vt_narrowing
    claim: 9
    figure: "13"
    paper: "The distributions are becoming narrower with increasing r"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_vt}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "Standard deviation of p(v_t) at r = 1, 4, 10 must fall; central values decide."

  - id: pdf_vr_narrowing
    claim: 9
    figure: "14b"
    paper: "The probability distributions of the fluctuational tangential, radial, and angular velocities of the disks become narrower with increasing distance from the inner boundary"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_vr}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "As pdf_vt_narrowing, for v_r."

  - id: pdf_spin_narrowing
    claim: 9
    figure: "14c"
    paper: "The probability distributions of the fluctuational tangential, radial, and angular velocities of the disks become narrower with increasing distance from the inner boundary"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_spin}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "As pdf_vt_narrowing, for s."

  - id: pdf_vt_exponential_flanks
    claim: 9
    figure: 14a
    paper: "The distributions of all three quantities v_t, v_r and s have exponentially decaying flanks at least for r = 4 and r = 10"
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_vt, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: >-
      Excess kurtosis is 0 for a Gaussian and 3 for a two-sided exponential. The histograms'
      finite range truncates the flanks and lowers the estimate, so we demand ≥ 1 (clearly
      non-Gaussian), not 3; the smaller of the two rings is tested.

  - id: pdf_vr_exponential_flanks
    claim: 9
    figure: 14b
    paper: "The distributions of all three quantities v_t, v_r and s have exponentially decaying flanks at least for r = 4 and r = 10"
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_vr, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: "As pdf_vt_exponential_flanks."

  - id: pdf_spin_exponential_flanks
    claim: 9
    figure: 14c
    paper: "The distributions of all three quantities v_t, v_r and s have exponentially decaying flanks at least for r = 4 and r = 10"
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_spin, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: "As pdf_vt_exponential_flanks."

  # ---- 10. Packing fraction ----------------------------------------------------------------
  - id: phi_0824_faster
    claim: 10
    figure: "15"
    paper: "Increasing the density by a certain amount (φ = 0.824) increases the velocities in the inner regions"
    quantity: {name: vt_difference, args: {a: {study: phi, select: {phi: 0.824}}, b: {study: phi, select: {phi: 0.811}}, r_range: [0.0, 4.0]}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "As e_n_06_higher: v_t(0.824) − v_t(0.811) in the shear zone must be positive."
    note: "φ is the paper's number (docs/config.md phi_definition = paper: geometric φ = 0.9911 φ); the paper does not say how it counted."

  - id: phi_0834_blocked
    claim: 10
    figure: "15"
    paper: "With even higher densities (φ = 0.834) the system becomes blocked, it is too dense so that hardly any shearing takes place."
    quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.834}}, den: {study: phi, select: {phi: 0.811}}, at: 3.0}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'Hardly any shearing': v_t at r = 3 at most a tenth of the φ = 0.811 run's, the same factor-10 criterion as phi_0784_no_shear."

  - id: phi_0793_shears
    claim: 10
    figure: "15"
    paper: "φ = 0.793 means that approximately the innermost layer of disks is removed, which should therefore be the lowest possible volume fraction for that motion of the disks"
    quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.793}}, den: {study: phi, select: {phi: 0.811}}, at: 1.0}}
    relation: {type: at_least, bound: 0.1}
    tolerance_reason: "'Still shears': the first layer (r = 1) moves at ≥ a tenth of the φ = 0.811 run's v_t; the threshold is shared with phi_0784_no_shear so the two judge one criterion."

  - id: phi_0784_no_shear
    claim: 10
    figure: "15"
    paper: "Thus, with φ = 0.784 no shearing takes place."
    quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.784}}, den: {study: phi, select: {phi: 0.811}}, at: 1.0}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'No shearing': v_t at r = 1 below a tenth of the φ = 0.811 run's (see phi_0793_shears)."

  # ---- 11. φ(r): layering and dilatancy ----------------------------------------------------
  - id: phi_r_layering_shear_zone
    claim: 11
    figure: "17"
    paper: "φ shows distinct oscillations … in the shear zone. These oscillations indicate that the disks are located in layers parallel to the wall"
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 6.0], what: strength}}
    relation: {type: at_least, bound: 0.3}
    tolerance_reason: >-
      'Distinct': a sine of the dominant period carries at least 30% of the variance of φ(r)
      about its straight-line trend in the band; without layering the best sine carries only
      what noise and curvature happen to share with it.

  - id: phi_r_layering_outer_wall
    claim: 11
    figure: "17"
    paper: "… and also close to the outer wall"
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 6.0], from_outer: true, what: strength}}
    relation: {type: at_least, bound: 0.3}
    tolerance_reason: "As phi_r_layering_shear_zone."

  - id: phi_r_period_shear_zone
    claim: 11
    figure: "17"
    paper: "φ shows distinct oscillations with a period of about one particle diameter in the shear zone"
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 6.0]}}
    relation: {type: close, value: 1.0, abs_tol: 0.25}
    tolerance_reason: >-
      'About one diameter': layers of a triangular packing along a wall are √3/2 d = 0.87 d
      apart and the mean diameter of the mixture is 1.03 d_small; ±0.25 covers both.

  - id: phi_r_period_outer_wall
    claim: 11
    figure: "17"
    paper: "… and also close to the outer wall"
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 6.0], from_outer: true}}
    relation: {type: close, value: 1.0, abs_tol: 0.25}
    tolerance_reason: "As phi_r_period_shear_zone; the band is 0.5 … 6 d from the outer ring."

  - id: phi_r_dilated_at_wheel
    claim: 11
    figure: "17"
    paper: "The density is lowest near the inner shearing wheel. This is reasonable because shearing is possible only in connection with dilatancy."
    quantity: {name: phi_band_difference, args: {study: reference, inner: [1.0, 4.0], outer: [8.0, 14.0]}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: "Mean φ in the shear zone below that outside. The band starts at r = 1 because the first half layer is depleted by the wall geometry alone, sheared or not."

  - id: phi_r_flat_outside
    claim: 11
    figure: "17"
    paper: "Outside it is almost constant."
    quantity: {name: phi_flatness, args: {study: reference, r_range: [8.0, 14.0], window: 2.0}}
    relation: {type: at_most, bound: 0.03}
    tolerance_reason: >-
      (max − min) / mean of the running mean (window 2 d, averaging the layering out) at most 3%,
      about the size of the dilatancy the claim before tests, so 'constant' means flatter than that.

  # ---- 12. Outer ring rotating -------------------------------------------------------------
  - id: outer_solid_block
    claim: 12
    figure: "18"
    paper: "Besides the disks within the innermost five disk radii, all disks follow the movement of the outer ring almost completely … almost like a solid block."
    quantity: {name: corotation, args: {study: outer, r_range: [3.0, 30.0]}}
    relation: {type: at_least, bound: 0.9}
    tolerance_reason: >-
      Mean angular velocity of the disks over the outer ring's, for r ≥ 3 (five radii = 2.5
      d_small, plus half a layer): 'almost completely' read as ≥ 90%.
    note: "v_t of this run is normalised by |ω_out| R_out, so a solid block has v_t = r'/R_out, not 1; the quantity divides that out."

  # ---- 13. Force chains and fabric ---------------------------------------------------------
  - id: force_chains_present
    claim: 13
    figure: "19"
    paper: "Large contact forces are found along so-called force chains which can clearly be seen in Fig. 19."
    quantity: {name: force_chain_extent, args: {study: reference, strong: 1.0}}
    relation: {type: at_least, bound: 5.0}
    tolerance_reason: >-
      The largest connected set of above-average contacts must span ≥ 5 d_small (Fig. 19's
      chains run over several diameters). A necessary sign of chains, not a proof.

  - id: fabric_shear_zone_peaks
    claim: 13
    figure: 20a
    paper: "In the shear zone, a triangular structure with preferred angles 90°, −30°, and +30° is obvious."
    quantity: {name: fabric_hist, args: {study: reference, ring: 0}}
    relation: {type: peaks_at, positions: [90.0, -30.0, 30.0], tol: 10.0, period: 180.0, min_prominence: 0.1}
    tolerance_reason: >-
      ±10°: a third of the 30° between neighbouring expected peaks; 90° and −90° are one axis. A
      maximum counts if its prominence is ≥ 10% of the histogram's range, so bin-to-bin noise
      is no peak.

  - id: fabric_shear_zone_into_rotation
    claim: 13
    figure: 20a
    paper: "The principal axes are tilted into the direction of the rotation of the inner ring … the angle −30° is found more frequently than the angle 30°."
    quantity: {name: fabric_asymmetry, args: {study: reference, ring: 0, angle: 30.0, relative_to: rotation}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "(h_into − h_against) / (h_into + h_against) > 0 for the ±30° peaks; a sign claim."
    note: >-
      Ambiguous in the paper: with angles counter-clockwise positive and the wheel turning
      counter-clockwise, 'tilted into the direction of rotation' means +30°, yet the text says
      −30° is more frequent; both hold only for a clockwise wheel. We test the rotation-relative
      statement (also what simple shear predicts: contacts along the compressive axis); the
      literal −30°/+30° heights are in the details.

  - id: fabric_reversed_into_rotation
    claim: 13
    figure: 20d
    paper: "If the rotation sense of the inner ring changes, the principal axis are tilted into the opposite direction"
    quantity: {name: fabric_asymmetry, args: {study: reversed, ring: 0, angle: 30.0, relative_to: rotation}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "As fabric_shear_zone_into_rotation, for the reversed run."

  - id: fabric_reversed_swaps
    claim: 13
    figure: 20d
    paper: "We note that the peaks at −30° and +30° are exchanged with respect to their magnitude."
    quantity: {name: fabric_swap, args: {a: reference, b: reversed, ring: 0}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: "Product of the two runs' (h(+30°) − h(−30°)) / (h(+30°) + h(−30°)): negative when the larger peak changes side."

  - id: fabric_middle_homogeneous
    claim: 13
    figure: 20b
    paper: "Farther outside, the distribution is more homogeneous"
    quantity: {name: fabric_contrast_ratio, args: {study: reference, ring: 1, against: [0, 2]}}
    relation: {type: at_most, bound: 1.0, strict: true}
    tolerance_reason: "Relative standard deviation of the ring 6.6 < r < 13.2 histogram below that of both other rings."

  - id: fabric_outer_peaks
    claim: 13
    figure: 20c
    paper: "Near the outer ring, again a very distinct triangular structure occurs"
    quantity: {name: fabric_hist, args: {study: reference, ring: 2}}
    relation: {type: peaks_at, positions: [90.0, -30.0, 30.0], tol: 10.0, period: 180.0, min_prominence: 0.1}
    tolerance_reason: "As fabric_shear_zone_peaks."

  - id: fabric_outer_equal
    claim: 13
    figure: 20c
    paper: "… but now, the peaks at −30° and +30° are equal."
    quantity: {name: fabric_asymmetry, args: {study: reference, ring: 2, angle: 30.0}}
    relation: {type: within, lo: -0.1, hi: 0.1}
    tolerance_reason: "'Equal': (h(+30°) − h(−30°)) / sum within ±0.1, i.e. heights within a ratio of 1.22."

  # ---- 14. Force distribution --------------------------------------------------------------
  - id: force_tail_exponent_fit
    claim: 14
    figure: 21b
    paper: "The distribution shows a distinct tail for high forces that can be fitted by an exponential function with an exponent between −0.6 f/<f> and −1.05 f/<f>."
    quantity: {name: force_tail_fit, args: {study: reference, x_min: 1.5}}
    relation: {type: within, lo: 0.6, hi: 1.05}
    tolerance_reason: "The paper's two guide lines exp(−0.6x) and exp(−1.05x) bracket its tail: the range is the claim, the interval ± 2 fit errors. Fitted from f/<f> = 1.5 on, past the maximum of p."

  - id: force_tail_exponent_reduction
    claim: 14
    figure: 21b
    paper: "… an exponent between −0.6 f/<f> and −1.05 f/<f>."
    quantity: {name: force_tail_attr, args: {study: reference}}
    relation: {type: within, lo: 0.6, hi: 1.05}
    tolerance_reason: "As force_tail_exponent_fit, with the reduction's own fit (force_pdf@tail_exponent); the two should agree."

  # ---- 15. Steady state -------------------------------------------------------------------
  - id: steady_reference_shear_zone
    claim: 15
    figure: Sec. IV
    paper: "After the first revolution … we did not recognize any systematic change in the averaged quantities."
    quantity: {name: block_drift, args: {study: reference, r_range: [0.0, 4.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: "The relative change of the shear-zone v_t over the blocks of revolutions 2–6, along its straight line, at most 10% from first block to last: the house's bound for 'unchanged' (alpha_shear_zone_unchanged reads 'does not influence' as a spread ≤ 10%). An equivalence test: the whole interval, seed spread included, must lie inside, so a noisy run cannot pass by its noise."

  - id: steady_reference_far_field
    claim: 15
    figure: Sec. IV
    paper: "After the first revolution … we did not recognize any systematic change in the averaged quantities."
    quantity: {name: block_drift, args: {study: reference, r_range: [8.0, 18.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: "As steady_reference_shear_zone, for the far field, where slow creep would show first."

  - id: steady_base_far_field
    claim: 15
    figure: Sec. IV
    paper: "After the first revolution … we did not recognize any systematic change in the averaged quantities."
    quantity: {name: block_drift, args: {study: base, r_range: [8.0, 18.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: "As steady_reference_far_field, for the base run (μ_bottom = 0)."
    note: "An independent run of the base case elsewhere still drifted in the far field during revolution 2 (DIGEST §5.15)."

  # ---- Experimental values stated in the text ---------------------------------------------
  - id: exp_vt_bimodal_near_wheel
    claim: experiment
    figure: "13"
    paper: "Experimentally, a non-Gaussian but bimodal distribution is measured with two peaks at v_t = 0 and v_t ≈ 0.6."
    quantity: {name: pdf_curve, args: {study: reference, var: pdf_vt, r_pdf: 1}}
    relation: {type: peaks_at, positions: [{experiment: vt_pdf_peak_r1_rest}, {experiment: vt_pdf_peak_r1_moving}], tol: 0.1, min_prominence: 0.1}
    tolerance_reason: >-
      ±0.1: the text gives ≈ 0.6 to one figure; each experimental peak needs a simulated maximum
      within 0.1 whose prominence is ≥ 10% of the density's range (noise wiggles are no mode).
    note: "The paper says its own simulation does not show the peak at rest ('we do not find in the simulation many disks at rest'), so a FAIL here agrees with the paper."

  - id: exp_transition_phi
    claim: experiment
    figure: "15"
    paper: "Howell, Behringer and Veje (PRL 82, 5241 (1999)): a continuous transition at packing fraction ≈ 0.776"
    quantity: {name: shear_transition_phi, args: {study: phi, at: 1.0, threshold: 0.1, reference: 0.811}}
    relation: {type: close, value: {experiment: phi_transition}, abs_tol: 0.01, n_sigma: 1}
    tolerance_reason: >-
      Our transition is bracketed by the densest run that does not shear and the next that does
      (same criterion as phi_0793_shears); its error is half that bracket, counted once (it is an
      interval, not a standard error). ±0.01 for the packing-fraction definitions: the paper's
      0.811 is 0.8038 geometrically (docs/config.md), and the experiment counts its own way.
    note: "The paper itself makes no numerical comparison with Howell et al.; a different cell and disks."

  - id: exp_fig4_vt_profile
    claim: experiment
    figure: "4"
    paper: "In the experiment, a strong decay of v_t from the inner ring outwards is observed … the velocities [of the simulation] are systematically too high."
    quantity: {name: experiment_profile_distance, args: {src: {study: base}, figure: "4"}}
    relation: {type: at_most, bound: 2.0}
    tolerance_reason: "chi ≤ 2: within twice the combined uncertainty on average (data/README.md). The paper expects disagreement for this run."
    note: "No digitised experimental curve exists; NOT COMPUTABLE until paper_checks/data/experiment.csv holds Fig. 4 rows."

  - id: exp_fig9_vt_profile
    claim: experiment
    figure: "9"
    paper: "μ_bottom = 2×10⁻⁵ … turned out to give the best agreement with the experiment."
    quantity: {name: experiment_profile_distance, args: {src: {study: reference}, figure: "9"}}
    relation: {type: at_most, bound: 2.0}
    tolerance_reason: "As exp_fig4_vt_profile; here the paper claims agreement."
    note: "No digitised experimental curve exists; NOT COMPUTABLE until paper_checks/data/experiment.csv holds Fig. 9 rows."
