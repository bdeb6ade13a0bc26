# The claims of S. Schöllmann, "Simulation of a two-dimensional shear cell", Phys. Rev. E 59, 889
# (1999), as checks against our reduced data.
#
# paper_claims  the paper's claims, numbered, in our words, with where they are in the paper
# figures       what the paper's figures draw (the curves, the axes' scale) where a check reads one
# rules         how a choice the paper leaves open is fixed, from its words and its figures as
#               drawn: one rule wherever the same words recur (docs/checks.md)
# claims        the checks. `claim` is a number of paper_claims ("experiment": values the paper
#               states for the experiment, or an outside source, not counted among the claims);
#               `paper` holds the paper's own words (each fragment between "…" verbatim, checked
#               by `python3 -m paper_checks.quotes PAPER.txt` against a copy of the text: the paper
#               is not distributed with the project); `outside` names a source that is not the
#               paper. Each check names a quantity function (paper_checks/quantities/) and a
#               relation (paper_checks/relations.py); values are computed from results/, never
#               typed in. `freedoms` lists every choice the check makes, fixed by the paper
#               (`fixed_by`, its words) or chosen by us (`rule`, with the alternatives whose
#               verdicts the checks table reports). A claim we do not reproduce FAILs: a tolerance
#               changes only with the reason written in tolerance_reason, never to make a check
#               pass, and an alternative never becomes the default because it passes.
#
# r is in units of d_small from the inner ring: the gap is r ∈ [0, 20.1].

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

paper_claims:
  1: {section: "II, III", figures: [Table II],
      text: "Table II is consistent: its contact duration t_c = 2.4 ms and restitution e_n = 0.3 follow from its k_n and γ_n, and its time step is t_c / 60."}
  2: {section: "IV C", figures: [],
      text: "Bottom friction μ_bottom = 2×10⁻⁵ stops a disk moving at 0.01 m/s in about 50 s."}
  3: {section: "Abstract; IV A", figures: ["4", "9"],
      text: "A shear zone next to the inner wall: v_t < 1 at the wall (sliding), an exponential decrease of v_t within the shear zone, and v_t at the noise level outside it."}
  4: {section: "IV A", figures: ["5"],
      text: "A higher Coulomb coefficient μ gives a larger v_t in the shear zone and a smaller one outside, the μ curves cross at r = 6, and even μ = 0.05 shears the granulate, through the rough wall."}
  5: {section: "IV A", figures: ["6"],
      text: "The restitution coefficient influences v_t weakly: e_n = 0.2 and 0.8 are almost indistinguishable, e_n = 0.6 slightly faster."}
  6: {section: "IV A", figures: ["7"],
      text: "Tangential springs (Eq. 5, k_t = α k_n) do not influence the shear zone; different α give no remarkably different v_t."}
  7: {section: "IV B", figures: ["8"],
      text: "Bottom friction reduces v_t, and a rather small μ_bottom (10⁻⁴) reduces it essentially."}
  8: {section: "IV C", figures: ["10"],
      text: "Between the wheel and r ≈ 4 the spin oscillates in sign, its magnitude decreasing with r (layers rolling on each other)."}
  9: {section: "IV C", figures: ["12", "13", "14"],
      text: "rms(v_t) falls steeply in the shear zone and slowly outside, comparable to v_t in the shear zone and larger than it outside; the distributions of v_t, v_r and s narrow with r and have exponential flanks at r = 4 and 10."}
  10: {section: "IV D", figures: ["15"],
       text: "φ = 0.824 raises v_t over φ = 0.811 in the inner region, φ = 0.834 is blocked, φ = 0.793 still shears and is about the lowest that does, φ = 0.784 does not shear."}
  11: {section: "IV D", figures: ["17"],
       text: "φ(r) oscillates with a period of about one diameter in the shear zone and near the outer wall, is lowest next to the wheel (dilatancy), and almost constant outside."}
  12: {section: "IV E", figures: ["18"],
       text: "With the outer ring turning and the inner at rest, all disks beyond the innermost five radii follow the outer ring almost like a solid block."}
  13: {section: "V", figures: ["19", "20"],
       text: "Force chains; the major axis of the per-disk fabric tensor prefers 90°, −30° and +30° in the shear zone, tilted into the wheel's rotation and swapped when it reverses; farther out the distribution is more homogeneous; near the outer ring it is triangular with equal ±30° peaks."}
  14: {section: "V", figures: ["21"],
       text: "p(f/⟨f⟩) of the normal contact forces has an exponential tail, with an exponent between −0.6 and −1.05."}
  15: {section: "IV", figures: [],
       text: "After the first revolution no systematic change of the averaged quantities is recognised: a steady state."}
  experiment: {section: "IV", figures: ["4", "9", "13", "15"],
               text: "Values the paper states for the experiment, and an outside reference, set against our simulation."}

figures:
  # what a check compares is what the figure draws; a figure read "as drawn" is read on its axes
  "5": {scale: semilog, study: mu, curves: [0.05, 0.2, 1.0],
        drawn: "caption: 'Semilogarithmic plot …'; legend μ = 1, μ = 0.2, μ = 0.05 and the experiment"}
  "6": {scale: linear, study: e_n, curves: [0.2, 0.6, 0.8],
        drawn: "tick labels −0.1 … 0.6, r from 0 to 10; legend e_n = 0.2, 0.6, 0.8 and the experiment"}
  "7": {scale: semilog, study: alpha, curves: null,
        drawn: "tick labels 1, 0.1, …, 10⁻⁵, r from 0 to 25; the α of the legend are lost in the OCR"}
  "8": {scale: semilog, study: mu_bottom, curves: [1.0e-6, 1.0e-5, 1.0e-4],
        drawn: "caption: 'Semilogarithmic plot …'; legend μ_bottom = 10⁻⁴ and two smaller values (the OCR: likely 10⁻⁵, 10⁻⁶)"}
  "12": {scale: linear, drawn: "tick labels 0 … 0.3, r from 0 to 20"}
  "15": {scale: linear, study: phi, curves: [0.784, 0.793, 0.811, 0.824, 0.834],
         drawn: "tick labels −0.1 … 0.6; legend φ = 0.784, 0.793, 0.811, 0.824, 0.834"}
  "21b": {scale: semilog, drawn: "caption: 'Semilogarithmic plot of the decrease for large normal contact forces'; x = f/⟨f⟩ from 0 to 20, p from 10⁻¹⁰ to 1, lines exp(−1.05 f/⟨f⟩) and exp(−0.6 f/⟨f⟩)"}

rules:
  # ---- where: bands of r ------------------------------------------------------------------
  shear_zone:
    kind: band
    words: ["shear zone", "shearing zone", "inner regions", "from the inner ring outwards"]
    text:
      - "r = 4 (near to the outer border of the shearing zone)"
      - "Between the inner wheel and r ≈ 4 the spin s oscillates"
    rule: >-
      The shear zone is r ∈ [0, 4]: the text puts r = 4 "near to the outer border of the
      shearing zone" and the spin's oscillation between the wheel and r ≈ 4. The alternatives
      move the border a layer in (3) or out (5), and to Fig. 20's ring "in the shear zone between
      r = 0 and r = 6.6". A check whose band must start later says why (a wall's own geometry).
    default: [0.0, 4.0]
    alternatives: [[0.0, 3.0], [0.0, 5.0], [0.0, 6.6]]
  outer_region:
    kind: band
    words: ["outer region", "outer area", "outside", "static area", "farther outside"]
    text:
      - "r = 10 (in the static area)"
      - "The width of the shear-zone is not influenced much by μ, i.e., the curves in Fig. 5 cross at r = 6."
    rule: >-
      Outside the shear zone is r ∈ [8, 18]: from two diameters past r = 6, where the text puts
      the width of the shear zone (the μ curves cross), to two diameters short of the outer wall
      (r = 20.1), whose own layering and order the text describes apart ("close to the outer
      wall"); r = 10 ("the static area") lies inside. Alternatives: from the crossing itself
      (6), from 10, and short of the outer wall's layering band (to 14).
    default: [8.0, 18.0]
    alternatives: [[6.0, 18.0], [10.0, 18.0], [8.0, 14.0]]
  first_layer:
    kind: band
    words: ["the first layer", "innermost layer", "at the shear wall", "close to the inner wall", "next to the shearing wheel"]
    text:
      - "φ = 0.793 means that approximately the innermost layer of disks is removed"
      - "r = 1 (next to the shearing wheel)"
    rule: >-
      The first layer is the disks whose centres lie within one diameter of the wheel, r ∈
      [0, 1], read as the band's mean (or its largest value where the claim is about every disk
      of it). Alternatives: the paper's own point "r = 1 (next to the shearing wheel)", and a
      band of one and a half diameters (a large disk's layer reaches r = 1.2).
    default: [0.0, 1.0]
  far_field_window:
    kind: window
    words: ["comparable to the noise level"]
    text:
      - "averaging over n = 1500 snapshots taken at intervals of Δt = 0.2 s during 5 revolutions of the inner ring, starting after the first revolution"
    rule: >-
      A quantity at the noise floor is averaged as the paper averages its slowest statistic, the
      fabric: over every revolution after the first (revolutions 2-6 of the reference run), not
      the second alone. Alternative: the kinematics' window, revolution 2.
  # ---- what "shears", "unchanged", "comparable", "homogeneous" mean ------------------------
  shears:
    kind: bound
    words: ["shearing takes place", "considerable shearing", "hardly any shearing", "no shearing", "blocked"]
    text:
      - "a considerable shearing of the granulate takes place"
      - "it is too dense so that hardly any shearing takes place"
      - "Thus, with φ = 0.784 no shearing takes place."
    rule: >-
      A run shears when its first layer (rule first_layer) moves at least a tenth of the wall
      speed, v_t ≥ 0.1: a decade above a packing that the wheel merely slides past, and the same
      number for μ and φ. "Hardly any" and "no" shearing are v_t < 0.1. Alternatives: 0.05 and
      0.2 (a factor 2 either way).
    default: 0.1
    alternatives: [0.05, 0.2]
  shears_against:
    kind: comparison
    words: ["shearing takes place"]
    text: ["a considerable shearing of the granulate takes place"]
    rule: >-
      "Shearing takes place" is said of the granulate and the wheel, so the first layer's v_t is
      read against the wall speed, not against another run. Alternative: against the Table II
      run of the same figure (φ = 0.811 in Fig. 15), as a comparison of curves.
  unchanged:
    kind: bound
    words: ["does not influence", "no systematic change", "not influenced much"]
    text:
      - "does not influence the shear zone"
      - "any systematic change in the averaged quantities"
    rule: >-
      Unchanged is a relative change of at most 10%: the spread (max − min) / mean of band means
      across a study, or the change of a band mean from the first block to the last. An
      equivalence: the whole interval must lie inside, so a noisy measurement cannot pass by its
      noise. Alternatives: 5% and 20%.
    default: 0.1
    alternatives: [0.05, 0.2]
  comparable:
    kind: bound
    words: ["comparable to"]
    text:
      - "The fluctuations of the tangential velocity are comparable to the v_t in the shear zone"
      - "In the outer region v_t is comparable to the noise level."
    rule: >-
      Comparable is the same order of magnitude: within a factor 3 either way (half a decade).
      Alternatives: a factor 2 and a factor 10.
    default: 3.0
    alternatives: [2.0, 10.0]
  homogeneous:
    kind: statistic
    words: ["more homogeneous", "homogenous distribution"]
    text:
      - "Farther outside, the distribution is more homogeneous"
      - "A homogenous distribution outside the shear zone as in Fig. 20(b)"
    rule: >-
      A histogram is more homogeneous than another when the relative spread of its bin heights
      (standard deviation over mean), less the spread that its samples spread evenly would show
      by Poisson noise alone, is smaller; both on one bin width (rule fabric_bins, for the ring
      with fewer samples), so that a ring with fewer disks does not look less homogeneous for its
      noise. Alternative: the raw spread, noise included.
  # ---- how to read a figure ----------------------------------------------------------------
  as_drawn:
    kind: scale
    words: ["steep", "slower", "remarkably different", "cross", "almost indistinguishable"]
    text: ["Semilogarithmic plot of the mean tangential velocity"]
    rule: >-
      A claim about how a figure looks is read on the paper's axes, as their tick labels draw
      them (figures: above): on a linear axis two curves differ by a difference of v_t, on a
      semilog axis by a ratio, and a slope is a slope of the plotted quantity. Alternative: the
      other scale.
  fabric_bins:
    kind: bins
    words: ["preferred angles", "peaks at −30° and +30°", "homogeneous"]
    text: ["a triangular structure with preferred angles 90°, −30°, and +30° is obvious"]
    rule: >-
      Fig. 20's histograms are read on bins centred on the preferred angles 90°, −30°, +30°: of
      10°, 20° or 30° (multiples of 10° that divide their 60° spacing, so a lower bin lies
      between two preferred ones), the narrowest at which one seed's disks of the ring, spread
      evenly, would put at least 100 in each bin (then one seed's Poisson noise in a bin, 10%,
      stays below the prominence a peak needs, 10% of the range); 30° if none does. Fixed by the
      counts, before any verdict (shearcell_analysis.fabric.rule_bin_width). Alternatives: each
      other width, and the stored 5° bins.
    default: rule
    alternatives: [5.0, 10.0, 20.0, 30.0]
  peak_tolerance:
    kind: bound
    words: ["preferred angles", "peaks at"]
    text: ["a triangular structure with preferred angles 90°, −30°, and +30° is obvious"]
    rule: >-
      An expected fabric peak is matched by a maximum within a third of the 30° between an
      expected peak and the bin between two of them: ±10°. Alternatives: ±5° and ±15°.
    default: 10.0
    alternatives: [5.0, 15.0]
  peak_prominence:
    kind: bound
    words: ["peaks", "distinct", "obvious"]
    text: ["a very distinct triangular structure occurs"]
    rule: >-
      A maximum is a peak when its prominence reaches a tenth of the curve's range, so that
      bin-to-bin noise is no peak. Alternatives: 5% and 20%.
    default: 0.1
    alternatives: [0.05, 0.2]
  force_tail_window:
    kind: window
    words: ["a distinct tail for high forces"]
    text:
      - "The distribution shows a distinct tail for high forces that can be fitted by an exponential function"
      - "The distribution becomes very noisy for small forces due to logarithmic binning and no clear statement is possible there."
    rule: >-
      The tail is fitted where the paper could fit it: the high forces, f/⟨f⟩ ≥ 1 (above the
      mean; the maximum of p lies below it and the small forces are "very noisy"), up to the end
      of Fig. 21(b)'s axis, f/⟨f⟩ = 20 (what the paper drew, and so what it fitted), as a
      straight line through ln p of the non-empty log bins, each bin one point as on the
      semilog plot (shearcell_analysis.forces.TAIL_WINDOW). Alternatives: the near tail [1, 3]
      and [1, 5], the middle [2, 8], from 1.5, the bins within four decades of the window's
      largest density, and the reduction's maximum-likelihood exponent on every force with
      f/⟨f⟩ ≥ 1 (beyond the axis too).
  force_contacts:
    kind: comparison
    words: ["normal contact forces"]
    text: ["we use 600 snapshots taken during one revolution of the inner ring and average over all disks"]
    rule: >-
      The contacts between disks, every disk's ("average over all disks"): the ring and bump
      contacts are the walls', not the granulate's force network. Alternative: with them, a
      reduction of its own (config/readings/forces_with_walls.yaml).
  whole_revolutions:
    kind: window
    words: ["after the first revolution", "no systematic change"]
    text:
      - "The following results are obtained during the second revolution of the cell."
      - "starting after the first revolution"
    rule: >-
      What the paper averages is a revolution's snapshots; "no systematic change" compares such
      averages after the first revolution: blocks of at least one revolution each, the first
      starting after the first revolution, at least four of them (a line and its error). A run
      that has fewer is NOT COMPUTABLE, however finely its one revolution is cut
      (paper_checks/quantities/steady.py).
  # ---- numbers the paper states ------------------------------------------------------------
  stated_number:
    kind: bound
    words: ["a number printed to n figures", "about"]
    text: ["Such a friction would have to act about 50 s"]
    rule: >-
      A number the paper prints is matched within half a unit of its last figure, the numbers
      that print so: 2.4 ms within ±0.05 ms, 0.3 within ±0.05, 4×10⁻⁵ s within ±0.5×10⁻⁵ s,
      "about 50 s" within ±5 s, "≈ 0.6" within ±0.05. Alternative: twice that.
  profile_distance:
    kind: bound
    words: ["agreement with the experiment"]
    text: []
    rule: >-
      A simulated profile agrees with a digitised experimental one when their chi-like distance
      (paper_checks/data/README.md) is at most 2: within twice the combined uncertainty on
      average.
  numerical:
    kind: bound
    words: []
    text: []
    rule: >-
      A comparison of our run with its own closed form is held to the accuracy of the run (its
      snapshot spacing, its regularisation): not a reading of the paper.
  # ---- single words, each fixed once --------------------------------------------------------
  exponential_straightness:
    kind: bound
    words: ["an exponential decrease"]
    text: ["shows an exponential decrease within the shear zone"]
    rule: >-
      An exponential decrease is a straight line on a semilog plot: R² of ln v_t against r at
      least 0.9, room for the layering wiggles, below which a plateau or a kink spanning a decade
      falls. Alternatives: 0.8 and 0.95.
    default: 0.9
    alternatives: [0.8, 0.95]
  noise_level:
    kind: bound
    words: ["the noise level"]
    text: ["to show the noise level in the “static” outer area"]
    rule: >-
      The noise level is where Fig. 9(b) draws the experiment's points of the static outer area,
      10⁻⁵ … 10⁻⁴ on its semilog axis (the text gives no number); comparable (rule comparable)
      is within a factor 3 of that range: 3.3×10⁻⁶ … 3×10⁻⁴. Alternatives: the factors 2 and 10
      of rule comparable, and at most the drawn points' upper end, 10⁻⁴.
  crossing:
    kind: comparison
    words: ["the curves in Fig. 5 cross at r = 6"]
    text: ["the curves in Fig. 5 cross at r = 6"]
    rule: >-
      The crossing of Fig. 5's outermost curves, μ = 1 and μ = 0.05 (the largest difference in
      friction), first sign change of their difference within the drawn shear zone and beyond,
      r ∈ [0, 15]; r = 6 is stated without error, and the profiles meet at a shallow angle
      sampled every ~0.4 d: ±2 d. Alternatives: the other pairs of Fig. 5's curves, ±1 and ±3,
      and the search to r = 18.
  weak:
    kind: bound
    words: ["weak dependence"]
    text: ["A weak dependence of the tangential velocity profile on the restitution coefficient"]
    rule: >-
      Weak is twice "unchanged": band means within ±10% of their mean, a spread ≤ 20%.
      Alternatives: 10% and 30%.
    default: 0.2
    alternatives: [0.1, 0.3]
  indistinguishable:
    kind: bound
    words: ["almost indistinguishable"]
    text: ["The data for e_n = 0.2 and e_n = 0.8 are almost indistinguishable"]
    rule: >-
      Almost indistinguishable on Fig. 6's linear axis: band means within 5% of each other, half
      of "unchanged". Alternatives: 2.5% and 10%.
    default: 0.05
    alternatives: [0.025, 0.1]
  profile_band:
    kind: band
    words: ["the tangential velocity profile", "tangential velocities"]
    text: ["A weak dependence of the tangential velocity profile on the restitution coefficient"]
    rule: >-
      A claim about "the profile" without a place is judged where the profile is seen to move on
      the figure: the shear zone (rule shear_zone) on a linear axis (Fig. 6), the shear zone and
      the decade of decay after it, r ∈ [0, 10], on a semilog axis (Fig. 7). Alternatives: the
      first layer, the whole drawn range.
  alpha_values:
    kind: comparison
    words: ["different values for α"]
    text: ["Since even different values for α do not produce remarkably different tangential velocities"]
    rule: >-
      Fig. 7's α values are lost in the OCR: the study's own α = 0 (Eq. 4, the main runs'
      law), 0.1, 0.5, 1. Alternatives: without α = 0 (Eq. 5 runs only), without α = 0.1 (the
      weakest springs; the text names α ≈ 0.5).
  remarkably_different:
    kind: bound
    words: ["remarkably different"]
    text: ["do not produce remarkably different tangential velocities"]
    rule: >-
      On Fig. 7's semilog axis a remarkable difference is a factor 2 (0.3 decade, a third of a
      tick spacing): the largest |log10 ratio| of two α runs at any r of the band at most 0.3.
      Alternatives: a factor 1.4 (0.15) and 3.2 (0.5).
    default: 0.3
    alternatives: [0.15, 0.5]
  essentially:
    kind: bound
    words: ["reduce … essentially"]
    text: ["suffices to reduce the tangential velocities essentially"]
    rule: >-
      Essentially is at least a factor 2 below the run without bottom friction, over the band
      where Fig. 8's curves separate, r ∈ [2, 8]. Alternatives: a factor 1.5 and 3.
    default: 0.5
    alternatives: [0.667, 0.333]
  separation_band:
    kind: band
    words: ["reduce the tangential velocities"]
    text: ["should reduce the tangential velocities of the disks in the shear cell"]
    rule: >-
      Bottom friction acts where the disks move but no longer feel the wheel: the band from the
      shear zone's middle to the outer region's start, r ∈ [2, 8], where Fig. 8's curves
      separate. Alternatives: the shear zone, the outer region.
    default: [2.0, 8.0]
  oscillation:
    kind: bound
    words: ["oscillates between negative and positive values"]
    text: ["the spin s oscillates between negative and positive values"]
    rule: >-
      Oscillates is at least two sign changes (negative, positive, negative, or the reverse),
      counting only points with |s| above a noise floor of 1% of rolling on the wheel (0.01, far
      below Fig. 10's ±0.4 scale); "≈ 4" is r < 4.5. Alternatives: the floor 0.005 and 0.02, the
      band to 4 and to 5.
  much_slower:
    kind: bound
    words: ["much slower"]
    text: ["whereas the decrease more outside is much slower"]
    rule: >-
      Much slower: the shear zone's slope at least twice the outside's (a uniform decrease gives
      1). Alternatives: 1.5 and 3.
    default: 2.0
    alternatives: [1.5, 3.0]
  ratio_statistic:
    kind: statistic
    words: ["comparable to the v_t", "larger than v_t in the outer area"]
    text: ["but they are larger than v_t in the outer area"]
    rule: >-
      rms(v_t) / |v_t| above 1, read as the median of the pointwise ratio over the band (the
      pointwise claim of the figures, robust to the few points where v_t crosses zero).
      Alternative: the ratio of the band means.
  flanks:
    kind: bound
    words: ["exponentially decaying flanks"]
    text: ["have exponentially decaying flanks at least for r = 4 and r = 10"]
    rule: >-
      Exponential flanks: excess kurtosis at least 1 (0 for a Gaussian, 3 for a two-sided
      exponential, lowered by the histograms' finite range), the smaller of r = 4 and 10.
      Alternatives: 0.5 and 2.
    default: 1.0
    alternatives: [0.5, 2.0]
  distinct_oscillations:
    kind: bound
    words: ["distinct oscillations"]
    text: ["φ shows distinct oscillations with a period of about one particle diameter"]
    rule: >-
      Distinct: a sine of the dominant period carries at least 30% of φ's variance about its
      straight-line trend in the band. The band is the shear zone (rule shear_zone) from half a
      diameter off the wall, where φ is the wall's excluded area rather than packing; the same
      width from the outer wall. Alternatives: 20% and 50%.
    default: 0.3
    alternatives: [0.2, 0.5]
  about_one_diameter:
    kind: bound
    words: ["about one particle diameter"]
    text: ["with a period of about one particle diameter"]
    rule: >-
      About one diameter: 1 ± 0.25 d_small, covering the layer spacing of a triangular packing
      (√3/2 d = 0.87 d) and the mixture's mean diameter (1.03 d_small). Alternatives: ± 0.15 and
      ± 0.35.
    default: 0.25
    alternatives: [0.15, 0.35]
  almost_constant:
    kind: bound
    words: ["almost constant"]
    text: ["The solid line in Fig. 17 is an average of the oscillations and shows the dilatancy in the shear zone more clearly. Outside it is almost constant."]
    rule: >-
      Almost constant: the running mean of φ over 2 d (which averages the layering out, as the
      paper's solid line does) varies by at most 3% of its mean, about the size of the dilatancy
      the claim before it tests. Alternatives: 2% and 5%.
    default: 0.03
    alternatives: [0.02, 0.05]
  running_average:
    kind: window
    words: ["an average of the oscillations"]
    text: ["The solid line in Fig. 17 is an average of the oscillations"]
    rule: >-
      The paper's solid line averages the layering out: a running mean over two layer spacings,
      2 d. Alternatives: 1 d (one layer, the reduction's phi_running) and 3 d.
    default: 2.0
    alternatives: [1.0, 3.0]
  five_radii:
    kind: band
    words: ["the innermost five disk radii"]
    text: ["Besides the disks within the innermost five disk radii"]
    rule: >-
      Five radii of the disks r is measured in (small ones): r ≥ 2.5, to the outer ring.
      Alternative: five radii of a large disk, r ≥ 3.03.
  almost_completely:
    kind: bound
    words: ["almost completely", "almost like a solid block"]
    text: ["all disks follow the movement of the outer ring almost completely"]
    rule: "Almost completely: at least 90% of the outer ring's angular velocity. Alternatives: 80% and 95%."
    default: 0.9
    alternatives: [0.8, 0.95]
  force_chain:
    kind: bound
    words: ["force chains which can clearly be seen"]
    text: ["Large contact forces are found along so-called force chains"]
    rule: >-
      A chain is a connected set of above-average contacts spanning at least 5 d_small (Fig. 19's
      chains run over several diameters): a necessary sign, not a proof. Alternatives: strong
      meaning 1.5 and 2 times the mean force; spans of 3 and 10 d.
  equal_peaks:
    kind: bound
    words: ["the peaks at −30° and +30° are equal"]
    text: ["the peaks at −30° and +30° are equal"]
    rule: >-
      Equal: (h(+30°) − h(−30°)) / sum within ±0.1, heights within a ratio of 1.22.
      Alternatives: ±0.05 and ±0.2.
    default: 0.1
    alternatives: [0.05, 0.2]
  shear_transition:
    kind: bound
    words: ["the lowest possible volume fraction"]
    text: []
    rule: >-
      Our transition (rule shears) is bracketed by the densest run that does not shear and the
      next that does; its error is half the bracket, counted once (a grid's resolution, not a
      standard error). ±0.01 for the packing-fraction definitions (the paper's 0.811 is 0.8038
      geometrically, and the experiment counts its own way). Alternative: ±0.02.

claims:

  # ---- 1. Table II is self-consistent --------------------------------------------------------
  - id: table2_contact_time
    claim: 1
    section: "III (Table II)"
    figure: Table II
    paper: "We adjusted the parameters k_n = 352.1 N/m and γ_n = 0.19 kg/s so that t_c and e_n take the values measured experimentally."
    quantity: {name: derived_contact, args: {key: t_c, study: reference, pair: small-small}}
    relation: {type: close, value: 2.4e-3, abs_tol: 5.0e-5}
    tolerance_reason: >-
      Table II prints t_c = 2.4×10⁻³ s: the numbers that print so, ±0.05 ms (rule stated_number).
      Masses m = G/g give 2.45 ms for two small disks, masses ρ·h·πa² give 2.18 ms.
    note: "Table II's t_c follows from k_n and γ_n only with m = G/g (docs/config.md, mass_model); the run's own derived value is tested."
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.abs_tol, default: 5.0e-5, alternatives: [1.0e-4]}
      - {name: pair, kind: comparison, fixed_by: "Contact duration", reason: "Table II's one t_c is that of the typical (small-small) pair"}

  - id: table2_restitution
    claim: 1
    section: "III (Table II)"
    figure: Table II
    paper: "We adjusted the parameters k_n = 352.1 N/m and γ_n = 0.19 kg/s so that t_c and e_n take the values measured experimentally."
    quantity: {name: derived_contact, args: {key: e_n, study: reference, pair: small-small}}
    relation: {type: close, value: 0.3, abs_tol: 0.05}
    tolerance_reason: >-
      One significant figure: 0.25 … 0.35 all print as 0.3 (rule stated_number). G/g masses
      give 0.28, ρ·h masses 0.22.
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.abs_tol, default: 0.05, alternatives: [0.1]}

  - id: table2_contact_time_collision
    claim: 1
    section: "II"
    figure: Table II
    paper: "The typical contact duration for small η is found to be t_c = π/ω … Note that t_c and e_n is strictly valid for small η only, since we use the condition f_ij · n_ij > 0 to determine when a contact ends."
    quantity: {name: derived_contact, args: {key: t_c_exact, study: reference, pair: small-small}}
    relation: {type: close, value: 2.4e-3, abs_tol: 5.0e-5}
    tolerance_reason: "As table2_contact_time."
    note: "t_c_exact is the kernel's integrated head-on collision under the paper's normal law (dissipation dropped where the total force would attract), not the small-η formula."
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.abs_tol, default: 5.0e-5, alternatives: [1.0e-4]}

  - id: table2_restitution_collision
    claim: 1
    section: "II"
    figure: Table II
    paper: "can be calculated as e_n = exp(−π η/ω) … strictly valid for small η only"
    quantity: {name: derived_contact, args: {key: e_n_exact, study: reference, pair: small-small}}
    relation: {type: close, value: 0.3, abs_tol: 0.05}
    tolerance_reason: "As table2_restitution."
    note: "The restitution a head-on collision actually has under the paper's contact law; Table II's 0.3 is the formula. A FAIL here is the paper's own small-η caveat made a number."
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.abs_tol, default: 0.05, alternatives: [0.1]}

  - id: table2_time_step
    claim: 1
    section: "II, III (Table II)"
    figure: Table II
    paper: "We compared several integration schemes and present here results obtained with the Verlet method using t_c/t_MD = 60."
    quantity: {name: time_step, args: {study: reference}}
    relation: {type: close, value: 4.0e-5, abs_tol: 5.0e-6}
    tolerance_reason: >-
      Table II prints t_MD = 4×10⁻⁵ s, one figure: ±0.5×10⁻⁵ s (rule stated_number); t_c / 60 =
      4.08×10⁻⁵ s with t_c = 2.45 ms.
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.abs_tol, default: 5.0e-6, alternatives: [1.0e-5]}

  # ---- 2. Bottom friction stops a lone disk -----------------------------------------------
  - id: bottom_friction_stop_paper
    claim: 2
    section: "IV C"
    figure: "—"
    paper: "Such a friction would have to act about 50 s to stop a disk with an initial velocity of 0.01 m/s"
    quantity: {name: stopping_time, args: {path: checks/bottom_stop/run.h5}}
    relation: {type: close, value: 50.0, rel_tol: 0.1}
    tolerance_reason: "'About 50 s', one figure: 45 … 55 s (rule stated_number)."
    note: "One-disk particles scene (μ_bottom = 2×10⁻⁵) run by workflow/rules/checks.smk; stopping time = zero of a line fitted to |v|(t) between 0.9 and 0.1 v0."
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.rel_tol, default: 0.1, alternatives: [0.2]}

  - id: bottom_friction_stop_analytic
    claim: 2
    section: "II (Eq. 7), IV C"
    figure: "—"
    paper: "Such a friction would have to act about 50 s to stop a disk with an initial velocity of 0.01 m/s"
    quantity: {name: stopping_time, args: {path: checks/bottom_stop/run.h5, against: analytic}}
    relation: {type: close, value: 1.0, rel_tol: 0.02}
    tolerance_reason: >-
      Ratio of our stopping time to v0 / (μ_bottom g) from the run's own config (Eq. 7 decelerates
      at μ_bottom g: 51 s). A constant deceleration is exact for Eq. 7 above v_reg; 2% allows the
      0.5 s snapshot spacing (1%) and the regularisation below v_reg = 1e-5 m/s.
    freedoms:
      - {name: tolerance, kind: bound, rule: numerical, at: relation.rel_tol, default: 0.02,
         no_alternative: "the run against its own closed form, held to the run's accuracy"}

  # ---- 3. Shear zone, sliding at the wall, exponential decay, noise outside ------------------
  - id: base_wall_sliding
    claim: 3
    section: "IV A"
    figure: "4"
    paper: "Note that v_t < 1 close to the inner wall, indicating that an essential portion of the particles at the shear wall are sliding."
    quantity: {name: vt_max_near_wall, args: {src: {study: base}, r_max: 1.0}}
    relation: {type: at_most, bound: 1.0, strict: true}
    tolerance_reason: "v_t = 1 is the wall's own speed; the paper states only '< 1', so the bound is 1."
    freedoms:
      - {name: bound, kind: bound, fixed_by: "Note that v_t < 1 close to the inner wall"}
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_max
        default: 1.0
        reason: "the largest v_t of the first layer [0, r_max]: every disk at the wall, not their mean"
        alternatives: [1.5]
      - {name: run, kind: comparison, fixed_by: "In Fig. 4 we compare the tangential velocities measured in the simulation with those from the experiment."}

  - id: reference_shear_zone_exponential
    claim: 3
    section: "Abstract; IV B"
    figure: 9b
    paper: "The distribution of tangential velocity of the disks shows an exponential decrease within the shear zone."
    quantity: {name: vt_log_fit, args: {src: {study: reference}, r_range: [0.0, 4.0], what: r2}}
    relation: {type: at_least, bound: 0.9}
    tolerance_reason: >-
      R² of a straight line fitted to ln v_t over the shear zone: 1 for a pure exponential
      (rule exponential_straightness).
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: bound, kind: bound, rule: exponential_straightness, at: relation.bound, default: 0.9}
      - {name: window, kind: window, fixed_by: "The following results are obtained during the second revolution of the cell."}

  - id: reference_shear_zone_decreasing
    claim: 3
    section: "Abstract; IV B"
    figure: 9b
    paper: "The distribution of tangential velocity of the disks shows an exponential decrease within the shear zone."
    quantity: {name: vt_log_fit, args: {src: {study: reference}, r_range: [0.0, 4.0], what: slope}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: "The sign of the fitted log-slope: a decrease, with no size given."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: bound, kind: bound, fixed_by: "shows an exponential decrease within the shear zone"}

  - id: reference_far_field_noise
    claim: 3
    section: "IV A, IV B"
    figure: 9b
    paper: "In the outer region v_t is comparable to the noise level. … to show the noise level in the “static” outer area."
    quantity: {name: vt_far_field_level, args: {src: {study: reference}, r_range: [8.0, 18.0], var: vt_mean_far}}
    relation: {type: within, lo: 3.3e-6, hi: 3.0e-4}
    tolerance_reason: >-
      Median |v_t| over the outer region, with the standard error of that median, comparable
      (within a factor 3, rule comparable) to the noise level that Fig. 9(b) draws, 10⁻⁵ … 10⁻⁴
      (rule noise_level).
    note: >-
      The first sentence is said of the experiment (Fig. 4), whose result the simulation's is
      "qualitatively the same" as; the noise level is read off Fig. 9(b)'s axis, where the
      experiment's points of the static area lie, not stated in the text.
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - name: comparable
        kind: bound
        rule: noise_level
        at: [relation.lo, relation.hi]
        default: [3.3e-6, 3.0e-4]
        alternatives:
          - [5.0e-6, 2.0e-4]
          - [1.0e-6, 1.0e-3]
          - {label: "at most the drawn points' upper end, 10⁻⁴", set: {relation: {type: at_most, bound: 1.0e-4}}}
      - name: window
        kind: window
        rule: far_field_window
        at: quantity.args.var
        default: vt_mean_far
        alternatives: [{label: "revolution 2 (vt_mean)", set: {quantity.args.var: vt_mean}}]

  # ---- 4. Friction coefficient μ ------------------------------------------------------------
  - id: mu_profiles_cross
    claim: 4
    section: "IV A"
    figure: "5"
    paper: "The width of the shear-zone is not influenced much by μ, i.e., the curves in Fig. 5 cross at r = 6."
    quantity: {name: vt_crossing_pair, args: {a: {study: mu, select: {mu: 1.0}}, b: {study: mu, select: {mu: 0.05}}}}
    relation: {type: crossing, value: 6.0, tol: 2.0, x_range: [0.0, 15.0]}
    tolerance_reason: >-
      The paper gives r = 6 with no error; the profiles meet at a shallow angle and are sampled
      every ~0.4 d, so where two noisy curves cross is uncertain by a layer or two: ±2 d (rule
      crossing). Only points where the two differ by more than 2 σ are sure of their sign.
    freedoms:
      - name: pair
        kind: comparison
        rule: crossing
        at: [quantity.args.a, quantity.args.b]
        default: [{study: mu, select: {mu: 1.0}}, {study: mu, select: {mu: 0.05}}]
        alternatives:
          - {label: "μ = 1 and μ = 0.2", set: {quantity.args.b: {study: mu, select: {mu: 0.2}}}}
          - {label: "μ = 0.2 and μ = 0.05", set: {quantity.args.a: {study: mu, select: {mu: 0.2}}}}
      - {name: tolerance, kind: bound, rule: crossing, at: relation.tol, default: 2.0, alternatives: [1.0, 3.0]}
      - {name: search band, kind: band, rule: crossing, at: relation.x_range, default: [0.0, 15.0], alternatives: [[0.0, 18.0]]}
      - {name: scale, kind: scale, fixed_by: "Semilogarithmic plot of the mean tangential velocity", reason: "a crossing is where the curves meet on any scale"}

  - id: mu_shear_zone_order
    claim: 4
    section: "IV A"
    figure: "5"
    paper: "Figure 5 shows that a higher friction coefficient μ leads to a larger tangential velocity in the shearing zone"
    quantity: {name: vt_study_series, args: {study: mu, r_range: [0.0, 4.0], values: [0.05, 0.2, 1.0]}}
    relation: {type: ordered, order: increasing}
    tolerance_reason: "An ordering with no size given: each step must be positive."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: curves, kind: comparison, fixed_by_figure: "5", at: quantity.args.values, default: [0.05, 0.2, 1.0]}

  - id: mu_outside_order
    claim: 4
    section: "IV A"
    figure: "5"
    paper: "a higher friction coefficient μ leads to a larger tangential velocity in the shearing zone but to smaller velocities outside"
    quantity: {name: vt_study_series, args: {study: mu, r_range: [8.0, 18.0], values: [0.05, 0.2, 1.0]}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "An ordering with no size given: each step must be negative."
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - {name: curves, kind: comparison, fixed_by_figure: "5", at: quantity.args.values, default: [0.05, 0.2, 1.0]}

  - id: mu_low_still_shears
    claim: 4
    section: "IV A"
    figure: "5"
    paper: "Note that even with very low Coulomb friction (μ = 0.05) a considerable shearing of the granulate takes place mostly due to the rough surface of the inner ring."
    quantity: {name: vt_band, args: {src: {study: mu, select: {mu: 0.05}}, r_range: [0.0, 1.0]}}
    relation: {type: at_least, bound: 0.1}
    tolerance_reason: "'Considerable shearing' is shearing (rule shears): the first layer moves at ≥ 10% of the wall speed."
    freedoms:
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_range
        default: [0.0, 1.0]
        alternatives:
          - [0.0, 1.5]
          - {label: "at r = 1", set: {quantity.args.r_range: null, quantity.args.at: 1.0}}
      - {name: threshold, kind: bound, rule: shears, at: relation.bound, default: 0.1}
      - name: against
        kind: comparison
        rule: shears_against
        no_alternative: "Fig. 5 has no Table II curve (μ = 0.44) to set it against; the wall speed is the only reference the sentence names"

  # ---- 5. Restitution coefficient e_n -------------------------------------------------------
  - id: e_n_weak_influence
    claim: 5
    section: "IV A"
    figure: "6"
    paper: "A weak dependence of the tangential velocity profile on the restitution coefficient e_n is found but no clear tendency can be evidenced."
    quantity: {name: vt_study_spread, args: {study: e_n, r_range: [0.0, 4.0], values: [0.2, 0.6, 0.8]}}
    relation: {type: at_most, bound: 0.2}
    tolerance_reason: "'Weak' (rule weak): the band means of Fig. 6's e_n runs within ±10% of their mean, a spread ≤ 20%."
    note: "Fig. 6 shows e_n = 0.2, 0.6, 0.8; the study's e_n = 0.3 run is left out of the paper's comparison."
    freedoms:
      - {name: curves, kind: comparison, fixed_by_figure: "6", at: quantity.args.values, default: [0.2, 0.6, 0.8]}
      - name: band
        kind: band
        rule: profile_band
        at: quantity.args.r_range
        default: [0.0, 4.0]
        alternatives: [[0.0, 1.0], [0.0, 10.0]]
      - {name: bound, kind: bound, rule: weak, at: relation.bound, default: 0.2}

  - id: e_n_02_08_alike
    claim: 5
    section: "IV A"
    figure: "6"
    paper: "The data for e_n = 0.2 and e_n = 0.8 are almost indistinguishable"
    quantity: {name: vt_study_spread, args: {study: e_n, r_range: [0.0, 4.0], values: [0.2, 0.8]}}
    relation: {type: at_most, bound: 0.05}
    tolerance_reason: "'Almost indistinguishable' on a linear plot (rule indistinguishable): band means within 5% of each other."
    freedoms:
      - {name: curves, kind: comparison, fixed_by: "The data for e_n = 0.2 and e_n = 0.8 are almost indistinguishable", at: quantity.args.values, default: [0.2, 0.8]}
      - name: band
        kind: band
        rule: profile_band
        at: quantity.args.r_range
        default: [0.0, 4.0]
        alternatives: [[0.0, 1.0], [0.0, 10.0]]
      - {name: bound, kind: bound, rule: indistinguishable, at: relation.bound, default: 0.05}

  - id: e_n_06_higher
    claim: 5
    section: "IV A"
    figure: "6"
    paper: "whereas the results for e_n = 0.6 show slightly larger tangential velocities"
    quantity: {name: vt_difference, args: {a: {study: e_n, select: {e_n: 0.6}}, b: [{study: e_n, select: {e_n: 0.2}}, {study: e_n, select: {e_n: 0.8}}], r_range: [0.0, 4.0]}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: >-
      A sign with no size ('slightly'): v_t(0.6) minus the larger of v_t(0.2), v_t(0.8) in the
      band must be positive.
    freedoms:
      - {name: curves, kind: comparison, fixed_by: "The data for e_n = 0.2 and e_n = 0.8 are almost indistinguishable, whereas the results for e_n = 0.6 show slightly larger"}
      - name: band
        kind: band
        rule: profile_band
        at: quantity.args.r_range
        default: [0.0, 4.0]
        alternatives: [[0.0, 1.0], [0.0, 10.0]]
      - {name: bound, kind: bound, fixed_by: "show slightly larger tangential velocities"}

  # ---- 6. Tangential springs α --------------------------------------------------------------
  - id: alpha_shear_zone_unchanged
    claim: 6
    section: "IV A"
    figure: "7"
    paper: "Figure 7 shows that a different strength of the tangential spring k_t in Eq. (5) does not influence the shear zone, while we evidence a very small effect in the outer region."
    quantity: {name: vt_study_spread, args: {study: alpha, r_range: [0.0, 4.0]}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'Does not influence' (rule unchanged): shear-zone band means within ±5% of their mean, a spread ≤ 10%."
    note: "The α values of Fig. 7 are lost in the OCR; the study's own α values are used (rule alpha_values)."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: bound, kind: bound, rule: unchanged, at: relation.bound, default: 0.1}
      - name: curves
        kind: comparison
        rule: alpha_values
        at: quantity.args.values
        default: null
        alternatives:
          - {label: "α = 0.1, 0.5, 1 (Eq. 5 only)", set: {quantity.args.values: [0.1, 0.5, 1.0]}}
          - {label: "α = 0, 0.5, 1", set: {quantity.args.values: [0.0, 0.5, 1.0]}}

  - id: alpha_profile_max_difference
    claim: 6
    section: "IV A"
    figure: "7"
    paper: "Since even different values for α do not produce remarkably different tangential velocities, we will use α = 0 in the following."
    quantity: {name: vt_study_max_log_ratio, args: {study: alpha, r_range: [0.0, 10.0]}}
    relation: {type: at_most, bound: 0.3}
    tolerance_reason: >-
      Read on Fig. 7's semilog axis (rule as_drawn): no two α runs differ by more than a factor 2
      (0.3 decade, rule remarkably_different) at any r of the band.
    freedoms:
      - name: scale
        kind: scale
        rule: as_drawn
        at: quantity.name
        default: vt_study_max_log_ratio
        alternatives:
          - {label: "linear: |Δv_t| ≤ 0.05 of the wall speed", set: {quantity.name: vt_study_max_difference, relation.bound: 0.05}}
      - {name: bound, kind: bound, rule: remarkably_different, at: relation.bound, default: 0.3}
      - name: band
        kind: band
        rule: profile_band
        at: quantity.args.r_range
        default: [0.0, 10.0]
        reason: "on a semilog axis the profile is seen over the shear zone and the decade of decay after it"
        alternatives: [[0.0, 4.0], [0.0, 18.0]]
      - name: curves
        kind: comparison
        rule: alpha_values
        at: quantity.args.values
        default: null
        alternatives:
          - {label: "α = 0.1, 0.5, 1 (Eq. 5 only)", set: {quantity.args.values: [0.1, 0.5, 1.0]}}
          - {label: "α = 0, 0.5, 1", set: {quantity.args.values: [0.0, 0.5, 1.0]}}

  # ---- 7. Bottom friction μ_bottom ----------------------------------------------------------
  - id: mu_bottom_reduces_vt
    claim: 7
    section: "IV B"
    figure: "8"
    paper: "From Fig. 8 we learn, that only a rather small value of the friction coefficient μ_bottom suffices to reduce the tangential velocities essentially."
    quantity: {name: vt_ratio, args: {num: {study: mu_bottom, select: {mu_bottom: 1.0e-4}}, den: {study: mu_bottom, select: {mu_bottom: 0.0}}, r_range: [2.0, 8.0]}}
    relation: {type: at_most, bound: 0.5}
    tolerance_reason: "'Essentially' (rule essentially): at least a factor 2 below the μ_bottom = 0 base run, in r ∈ [2, 8] where Fig. 8's curves separate."
    freedoms:
      - {name: bound, kind: bound, rule: essentially, at: relation.bound, default: 0.5}
      - name: band
        kind: band
        rule: separation_band
        at: quantity.args.r_range
        default: [2.0, 8.0]
        alternatives: [[0.0, 4.0], [8.0, 18.0]]
      - {name: against, kind: comparison, fixed_by: "Including such friction according to Eq. (7)", reason: "reduced against the run without it (μ_bottom = 0)"}

  - id: mu_bottom_order
    claim: 7
    section: "IV B"
    figure: "8"
    paper: "Including such friction according to Eq. (7) … should reduce the tangential velocities of the disks in the shear cell."
    quantity: {name: vt_study_series, args: {study: mu_bottom, r_range: [2.0, 8.0], values: [1.0e-6, 1.0e-5, 1.0e-4]}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "An ordering with no size given: more bottom friction, less v_t, over Fig. 8's three values."
    note: "The two smaller μ_bottom of Fig. 8 are unreadable in the OCR (likely 10⁻⁵, 10⁻⁶); the study's own values are used."
    freedoms:
      - {name: curves, kind: comparison, fixed_by_figure: "8", at: quantity.args.values, default: [1.0e-6, 1.0e-5, 1.0e-4]}
      - name: band
        kind: band
        rule: separation_band
        at: quantity.args.r_range
        default: [2.0, 8.0]
        alternatives: [[0.0, 4.0], [8.0, 18.0]]

  # ---- 8. Spin oscillates in sign ----------------------------------------------------------
  - id: spin_sign_oscillation
    claim: 8
    section: "IV C"
    figure: "10"
    paper: "Between the inner wheel and r ≈ 4 the spin s oscillates between negative and positive values"
    quantity: {name: spin_profile, args: {src: {study: reference}}}
    relation: {type: sign_changes, min_count: 2, x_range: [0.0, 4.5], min_abs: 0.01}
    tolerance_reason: "'Oscillates' (rule oscillation): at least two sign changes between points with |s| > 0.01, r < 4.5 for '≈ 4'."
    note: "Sign convention s = −ω_z d_small / (2 ω_in R_in) (docs/data-format.md §2); a sign change count does not depend on it."
    freedoms:
      - {name: band, kind: band, rule: oscillation, at: relation.x_range, default: [0.0, 4.5], alternatives: [[0.0, 4.0], [0.0, 5.0]]}
      - {name: noise floor, kind: bound, rule: oscillation, at: relation.min_abs, default: 0.01, alternatives: [0.005, 0.02]}
      - {name: count, kind: bound, rule: oscillation, at: relation.min_count, default: 2, no_alternative: "one change is no oscillation, and the sentence asks for no more"}

  - id: spin_amplitude_decreasing
    claim: 8
    section: "IV C"
    figure: "10"
    paper: "i.e., the rotation sense of the disk changes and the magnitude decreases with increasing r."
    quantity: {name: spin_lobe_amplitudes, args: {src: {study: reference}, r_range: [0.0, 4.5], min_abs: 0.01}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "The peak |s| of each lobe of one sign, from the wheel outwards, must fall, over the band of the same sentence's oscillation."
    freedoms:
      - {name: band, kind: band, rule: oscillation, at: quantity.args.r_range, default: [0.0, 4.5], alternatives: [[0.0, 4.0], [0.0, 6.0]]}
      - {name: noise floor, kind: bound, rule: oscillation, at: quantity.args.min_abs, default: 0.01, alternatives: [0.005, 0.02]}

  # ---- 9. Fluctuations and distributions ---------------------------------------------------
  - id: rms_steep_then_slow
    claim: 9
    section: "IV C"
    figure: "12"
    paper: "As an example, we show in Fig. 12 the rms for v_t. A steep decrease within the shear zone can be found whereas the decrease more outside is much slower."
    quantity: {name: rms_slope_ratio, args: {src: {study: reference}, inner: [0.0, 4.0], outer: [8.0, 18.0], scale: linear}}
    relation: {type: at_least, bound: 2.0}
    tolerance_reason: >-
      'Much slower' (rule much_slower): the slope of rms(v_t) in the shear zone at least twice
      that outside, read as Fig. 12 draws it (linear axes, 0 … 0.3, rule as_drawn): a uniform
      decrease gives 1 and fails.
    freedoms:
      - {name: inner band, kind: band, rule: shear_zone, at: quantity.args.inner, default: [0.0, 4.0]}
      - {name: outer band, kind: band, rule: outer_region, at: quantity.args.outer, default: [8.0, 18.0]}
      - {name: scale, kind: scale, rule: as_drawn, at: quantity.args.scale, default: linear, alternatives: [log]}
      - {name: bound, kind: bound, rule: much_slower, at: relation.bound, default: 2.0}

  - id: rms_exceeds_mean_outside
    claim: 9
    section: "IV C"
    figure: "12"
    paper: "The fluctuations of the tangential velocity are comparable to the v_t in the shear zone, but they are larger than v_t in the outer area."
    quantity: {name: rms_over_mean, args: {src: {study: reference}, r_range: [8.0, 18.0]}}
    relation: {type: at_least, bound: 1.0, strict: true}
    tolerance_reason: "'Larger than' (rule ratio_statistic): the median of rms(v_t) / |v_t| over the outer area above 1."
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - {name: statistic, kind: statistic, rule: ratio_statistic, alternatives: [{label: "ratio of band means", set: {quantity.args.statistic: band_means}}]}
      - {name: bound, kind: bound, fixed_by: "but they are larger than v_t in the outer area"}

  - id: rms_comparable_in_shear_zone
    claim: 9
    section: "IV C"
    figure: "12"
    paper: "The fluctuations of the tangential velocity are comparable to the v_t in the shear zone"
    quantity: {name: rms_over_mean, args: {src: {study: reference}, r_range: [0.0, 4.0]}}
    relation: {type: within, lo: 0.333, hi: 3.0}
    tolerance_reason: "'Comparable' (rule comparable): the same order of magnitude, rms / v_t within a factor 3 either way."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - name: comparable
        kind: bound
        rule: comparable
        at: [relation.lo, relation.hi]
        default: [0.333, 3.0]
        reason: "the factor 3 of rule comparable, either way"
        alternatives: [[0.5, 2.0], [0.1, 10.0]]
      - {name: statistic, kind: statistic, rule: ratio_statistic, alternatives: [{label: "ratio of band means", set: {quantity.args.statistic: band_means}}]}

  - id: pdf_vt_narrowing
    claim: 9
    section: "IV C"
    figure: "13"
    paper: "It can be seen that the distributions are becoming narrower with increasing r"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_vt}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "The width (the rms the paper quantifies distributions with) of p(v_t) at r = 1, 4, 10 must fall."
    freedoms:
      - {name: rings, kind: position, fixed_by: "we show distributions for v_t at three different rings of width Δr = 1/2 and different radii r = 1"}
      - {name: width, kind: statistic, fixed_by: "To quantify the distributions we use the root-mean-square (rms)"}

  - id: pdf_vr_narrowing
    claim: 9
    section: "IV C"
    figure: "14b"
    paper: "The probability distributions of the fluctuational tangential, radial, and angular velocities of the disks become narrower with increasing distance from the inner boundary"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_vr}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "As pdf_vt_narrowing, for v_r."
    freedoms:
      - {name: rings, kind: position, fixed_by: "we show distributions for v_t at three different rings of width Δr = 1/2 and different radii r = 1"}
      - {name: width, kind: statistic, fixed_by: "To quantify the distributions we use the root-mean-square (rms)"}

  - id: pdf_spin_narrowing
    claim: 9
    section: "IV C"
    figure: "14c"
    paper: "The probability distributions of the fluctuational tangential, radial, and angular velocities of the disks become narrower with increasing distance from the inner boundary"
    quantity: {name: pdf_widths, args: {study: reference, var: pdf_spin}}
    relation: {type: ordered, order: decreasing}
    tolerance_reason: "As pdf_vt_narrowing, for s."
    freedoms:
      - {name: rings, kind: position, fixed_by: "we show distributions for v_t at three different rings of width Δr = 1/2 and different radii r = 1"}
      - {name: width, kind: statistic, fixed_by: "To quantify the distributions we use the root-mean-square (rms)"}

  - id: pdf_vt_exponential_flanks
    claim: 9
    section: "IV C"
    figure: 14a
    paper: "The semilogarithmic plots in Fig. 14 show that the distributions of all three quantities v_t, v_r, and s have exponentially decaying flanks at least for r = 4 and r = 10."
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_vt, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: >-
      Excess kurtosis is 0 for a Gaussian and 3 for a two-sided exponential; the histograms'
      finite range lowers it, so ≥ 1 (rule flanks); the smaller of the two rings is tested.
    freedoms:
      - {name: rings, kind: position, fixed_by: "at least for r = 4 and r = 10"}
      - {name: bound, kind: bound, rule: flanks, at: relation.bound, default: 1.0}

  - id: pdf_vr_exponential_flanks
    claim: 9
    section: "IV C"
    figure: 14b
    paper: "The semilogarithmic plots in Fig. 14 show that the distributions of all three quantities v_t, v_r, and s have exponentially decaying flanks at least for r = 4 and r = 10."
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_vr, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: "As pdf_vt_exponential_flanks."
    freedoms:
      - {name: rings, kind: position, fixed_by: "at least for r = 4 and r = 10"}
      - {name: bound, kind: bound, rule: flanks, at: relation.bound, default: 1.0}

  - id: pdf_spin_exponential_flanks
    claim: 9
    section: "IV C"
    figure: 14c
    paper: "The semilogarithmic plots in Fig. 14 show that the distributions of all three quantities v_t, v_r, and s have exponentially decaying flanks at least for r = 4 and r = 10."
    quantity: {name: pdf_excess_kurtosis, args: {study: reference, var: pdf_spin, r_pdf: [4, 10]}}
    relation: {type: at_least, bound: 1.0}
    tolerance_reason: "As pdf_vt_exponential_flanks."
    freedoms:
      - {name: rings, kind: position, fixed_by: "at least for r = 4 and r = 10"}
      - {name: bound, kind: bound, rule: flanks, at: relation.bound, default: 1.0}

  # ---- 10. Packing fraction ----------------------------------------------------------------
  - id: phi_0824_faster
    claim: 10
    section: "IV D"
    figure: "15"
    paper: "In Fig. 15 we show that increasing the density by a certain amount (φ = 0.824) increases the velocities in the inner regions."
    quantity: {name: vt_difference, args: {a: {study: phi, select: {phi: 0.824}}, b: {study: phi, select: {phi: 0.811}}, r_range: [0.0, 4.0]}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "A sign with no size: v_t(0.824) − v_t(0.811) in the inner regions (the shear zone) must be positive."
    note: "φ is the paper's number (docs/config.md phi_definition = paper: geometric φ = 0.9911 φ); the paper does not say how it counted."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: against, kind: comparison, fixed_by: "For the previous results we used φ = 0.811."}

  - id: phi_0834_blocked
    claim: 10
    section: "IV D"
    figure: "15"
    paper: "With even higher densities (φ = 0.834) the system becomes blocked, it is too dense so that hardly any shearing takes place."
    quantity: {name: vt_band, args: {src: {study: phi, select: {phi: 0.834}}, r_range: [0.0, 1.0]}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'Hardly any shearing' (rule shears): the first layer moves at less than a tenth of the wall speed."
    freedoms:
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_range
        default: [0.0, 1.0]
        alternatives:
          - [0.0, 1.5]
          - {label: "at r = 1", set: {quantity.args.r_range: null, quantity.args.at: 1.0}}
      - {name: threshold, kind: bound, rule: shears, at: relation.bound, default: 0.1}
      - name: against
        kind: comparison
        rule: shears_against
        alternatives:
          - {label: "a tenth of the φ = 0.811 run's first layer", set: {quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.834}}, den: {study: phi, select: {phi: 0.811}}, r_range: [0.0, 1.0]}}}}

  - id: phi_0793_shears
    claim: 10
    section: "IV D"
    figure: "15"
    paper: "φ = 0.793 means that approximately the innermost layer of disks is removed, which should therefore be the lowest possible volume fraction for that motion of the disks"
    quantity: {name: vt_band, args: {src: {study: phi, select: {phi: 0.793}}, r_range: [0.0, 1.0]}}
    relation: {type: at_least, bound: 0.1}
    tolerance_reason: "'Still shears' (rule shears): the first layer moves at at least a tenth of the wall speed."
    freedoms:
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_range
        default: [0.0, 1.0]
        alternatives:
          - [0.0, 1.5]
          - {label: "at r = 1", set: {quantity.args.r_range: null, quantity.args.at: 1.0}}
      - {name: threshold, kind: bound, rule: shears, at: relation.bound, default: 0.1}
      - name: against
        kind: comparison
        rule: shears_against
        alternatives:
          - {label: "a tenth of the φ = 0.811 run's first layer", set: {quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.793}}, den: {study: phi, select: {phi: 0.811}}, r_range: [0.0, 1.0]}}}}

  - id: phi_0784_no_shear
    claim: 10
    section: "IV D"
    figure: "15"
    paper: "Thus, with φ = 0.784 no shearing takes place."
    quantity: {name: vt_band, args: {src: {study: phi, select: {phi: 0.784}}, r_range: [0.0, 1.0]}}
    relation: {type: at_most, bound: 0.1}
    tolerance_reason: "'No shearing' (rule shears): the first layer moves at less than a tenth of the wall speed."
    freedoms:
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_range
        default: [0.0, 1.0]
        alternatives:
          - [0.0, 1.5]
          - {label: "at r = 1", set: {quantity.args.r_range: null, quantity.args.at: 1.0}}
      - {name: threshold, kind: bound, rule: shears, at: relation.bound, default: 0.1}
      - name: against
        kind: comparison
        rule: shears_against
        alternatives:
          - {label: "a tenth of the φ = 0.811 run's first layer", set: {quantity: {name: vt_ratio, args: {num: {study: phi, select: {phi: 0.784}}, den: {study: phi, select: {phi: 0.811}}, r_range: [0.0, 1.0]}}}}

  # ---- 11. φ(r): layering and dilatancy ----------------------------------------------------
  - id: phi_r_layering_shear_zone
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "φ shows distinct oscillations with a period of about one particle diameter in the shear zone and also close to the outer wall. These oscillations indicate that the disks are located in layers parallel to the wall within the shear zone."
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 4.0], what: strength}}
    relation: {type: at_least, bound: 0.3}
    tolerance_reason: >-
      'Distinct' (rule distinct_oscillations): a sine of the dominant period carries at least
      30% of the variance of φ(r) about its straight-line trend in the band.
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.5, 4.0], reason: "from half a diameter off the wall (rule distinct_oscillations)"}
      - {name: bound, kind: bound, rule: distinct_oscillations, at: relation.bound, default: 0.3}

  - id: phi_r_layering_outer_wall
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "φ shows distinct oscillations with a period of about one particle diameter in the shear zone and also close to the outer wall."
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 4.0], from_outer: true, what: strength}}
    relation: {type: at_least, bound: 0.3}
    tolerance_reason: "As phi_r_layering_shear_zone; the band is 0.5 … 4 d from the outer ring."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.5, 4.0], reason: "the shear zone's width from the outer wall, from half a diameter off it"}
      - {name: bound, kind: bound, rule: distinct_oscillations, at: relation.bound, default: 0.3}

  - id: phi_r_period_shear_zone
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "φ shows distinct oscillations with a period of about one particle diameter in the shear zone"
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 4.0]}}
    relation: {type: close, value: 1.0, abs_tol: 0.25}
    tolerance_reason: "'About one diameter' (rule about_one_diameter): 1 ± 0.25 d_small."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.5, 4.0], reason: "from half a diameter off the wall (rule distinct_oscillations)"}
      - {name: tolerance, kind: bound, rule: about_one_diameter, at: relation.abs_tol, default: 0.25}

  - id: phi_r_period_outer_wall
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "φ shows distinct oscillations with a period of about one particle diameter in the shear zone and also close to the outer wall."
    quantity: {name: phi_period, args: {study: reference, r_range: [0.5, 4.0], from_outer: true}}
    relation: {type: close, value: 1.0, abs_tol: 0.25}
    tolerance_reason: "As phi_r_period_shear_zone; the band is 0.5 … 4 d from the outer ring."
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.5, 4.0], reason: "the shear zone's width from the outer wall, from half a diameter off it"}
      - {name: tolerance, kind: bound, rule: about_one_diameter, at: relation.abs_tol, default: 0.25}

  - id: phi_r_dilated_at_wheel
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "The density is lowest near the inner shearing wheel. This is reasonable because shearing is possible only in connection with dilatancy."
    quantity: {name: phi_band_difference, args: {study: reference, inner: [1.0, 4.0], outer: [8.0, 18.0]}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: "Mean φ in the shear zone below that outside: a sign."
    freedoms:
      - {name: inner band, kind: band, rule: shear_zone, at: quantity.args.inner, default: [1.0, 4.0], reason: "from r = 1: the first diameter is depleted by the wall's excluded area alone, sheared or not"}
      - {name: outer band, kind: band, rule: outer_region, at: quantity.args.outer, default: [8.0, 18.0]}

  - id: phi_r_flat_outside
    claim: 11
    section: "IV D"
    figure: "17"
    paper: "The solid line in Fig. 17 is an average of the oscillations and shows the dilatancy in the shear zone more clearly. Outside it is almost constant."
    quantity: {name: phi_flatness, args: {study: reference, r_range: [8.0, 18.0], window: 2.0}}
    relation: {type: at_most, bound: 0.03}
    tolerance_reason: "(max − min) / mean of the running mean of φ outside at most 3% (rule almost_constant)."
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - {name: running window, kind: window, rule: running_average, at: quantity.args.window, default: 2.0}
      - {name: bound, kind: bound, rule: almost_constant, at: relation.bound, default: 0.03}

  # ---- 12. Outer ring rotating -------------------------------------------------------------
  - id: outer_solid_block
    claim: 12
    section: "IV E"
    figure: "18"
    paper: "Besides the disks within the innermost five disk radii, all disks follow the movement of the outer ring almost completely. … the disk packing follows its motion almost like a solid block."
    quantity: {name: corotation, args: {study: outer, r_range: [2.5, 30.0]}}
    relation: {type: at_least, bound: 0.9}
    tolerance_reason: >-
      Mean angular velocity of the disks over the outer ring's beyond five small radii (r ≥ 2.5,
      rule five_radii), 'almost completely' at least 90% (rule almost_completely).
    note: "v_t of this run is normalised by |ω_out| R_out, so a solid block has v_t = r'/R_out, not 1; the quantity divides that out."
    freedoms:
      - {name: band, kind: band, rule: five_radii, at: quantity.args.r_range, default: [2.5, 30.0], alternatives: [[3.03, 30.0]]}
      - {name: bound, kind: bound, rule: almost_completely, at: relation.bound, default: 0.9}

  # ---- 13. Force chains and fabric ---------------------------------------------------------
  - id: force_chains_present
    claim: 13
    section: "V"
    figure: "19"
    paper: "Large contact forces are found along so-called force chains"
    quantity: {name: force_chain_extent, args: {study: reference, strong: 1.0}}
    relation: {type: at_least, bound: 5.0}
    tolerance_reason: >-
      The largest connected set of above-average contacts must span ≥ 5 d_small (rule
      force_chain). A necessary sign of chains, not a proof.
    freedoms:
      - {name: strong, kind: bound, rule: force_chain, at: quantity.args.strong, default: 1.0, alternatives: [1.5, 2.0]}
      - {name: extent, kind: bound, rule: force_chain, at: relation.bound, default: 5.0, alternatives: [3.0, 10.0]}

  - id: fabric_shear_zone_peaks
    claim: 13
    section: "V"
    figure: 20a
    paper: "In the shear zone [Figs. 20(a) and 20(d)], a triangular structure with preferred angles 90°, −30°, and +30° is obvious."
    quantity: {name: fabric_hist, args: {study: reference, ring: 0, bin_width: rule}}
    relation: {type: peaks_at, positions: [90.0, -30.0, 30.0], tol: 10.0, period: 180.0, min_prominence: 0.1}
    tolerance_reason: >-
      Each preferred angle needs a maximum within ±10° (rule peak_tolerance) whose prominence is
      ≥ 10% of the histogram's range (rule peak_prominence), and no other maximum: the three are
      the structure. 90° and −90° are one axis.
    freedoms:
      - {name: quantity, kind: quantity, fixed_by: "we measure the orientation as the angle between the major principal axis and the radial direction"}
      - {name: ring, kind: band, fixed_by: "In the shear zone between r = 0 and r = 6.6"}
      - {name: window, kind: window, fixed_by: "averaging over n = 1500 snapshots taken at intervals of Δt = 0.2 s during 5 revolutions of the inner ring, starting after the first revolution"}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}
      - {name: tolerance, kind: bound, rule: peak_tolerance, at: relation.tol, default: 10.0}
      - {name: prominence, kind: bound, rule: peak_prominence, at: relation.min_prominence, default: 0.1}

  - id: fabric_shear_zone_into_rotation
    claim: 13
    section: "V"
    figure: 20a
    paper: "For an essential fraction of the particles in the shear zone, the principal axis are tilted into the direction of the rotation of the inner ring … Only in the shear zone, more fabric tensors are oriented along −30° than along +30° [Fig. 20(d)] whereas in Fig. 20(a) we measured the opposite."
    quantity: {name: fabric_asymmetry, args: {study: reference, ring: 0, angle: 30.0, relative_to: rotation, bin_width: rule}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "(h_into − h_against) / (h_into + h_against) > 0 for the ±30° bins; a sign claim."
    note: >-
      The per-panel sentence settles the sign: Fig. 20(a), the wheel turning counter-clockwise
      (angles counter-clockwise positive), has more axes along +30° than −30°, tilted into the
      rotation; Fig. 20(d), the wheel reversed, more along −30°. The paragraph before, "the angle
      −30° is found more frequently than the angle 30°", speaks of Figs. 20(a) and 20(d)
      together and, its signs dropped by the OCR, cannot decide it. So the check is the
      rotation-relative statement, which for our counter-clockwise reference is h(+30°) >
      h(−30°), also what simple shear predicts (contacts along the compressive axis).
    freedoms:
      - {name: sign, kind: comparison, fixed_by: "more fabric tensors are oriented along −30° than along +30° [Fig. 20(d)] whereas in Fig. 20(a) we measured the opposite"}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}

  - id: fabric_reversed_into_rotation
    claim: 13
    section: "V"
    figure: 20d
    paper: "If the rotation sense of the inner ring changes, the principal axis are tilted into the opposite direction … Only in the shear zone, more fabric tensors are oriented along −30° than along +30° [Fig. 20(d)]"
    quantity: {name: fabric_asymmetry, args: {study: reversed, ring: 0, angle: 30.0, relative_to: rotation, bin_width: rule}}
    relation: {type: at_least, bound: 0.0, strict: true}
    tolerance_reason: "As fabric_shear_zone_into_rotation, for the reversed run."
    freedoms:
      - {name: sign, kind: comparison, fixed_by: "more fabric tensors are oriented along −30° than along +30° [Fig. 20(d)] whereas in Fig. 20(a) we measured the opposite"}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}

  - id: fabric_reversed_swaps
    claim: 13
    section: "V"
    figure: 20d
    paper: "In Fig. 20(d) we present the data for an opposite rotation sense of the inner ring, to be compared to Fig. 20(a). We note that the peaks at −30° and +30° are exchanged with respect to their magnitude."
    quantity: {name: fabric_swap, args: {a: reference, b: reversed, ring: 0, bin_width: rule}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: "Product of the two runs' (h(+30°) − h(−30°)) / (h(+30°) + h(−30°)): negative when the larger peak changes side."
    freedoms:
      - {name: comparison, kind: comparison, fixed_by: "to be compared to Fig. 20(a)"}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}

  - id: fabric_middle_homogeneous
    claim: 13
    section: "V"
    figure: 20b
    paper: "Farther outside, the distribution is more homogeneous … A homogenous distribution outside the shear zone as in Fig. 20(b) is due to the missing influence of both dilation and geometrical order due to a wall."
    quantity: {name: fabric_contrast_excess, args: {study: reference, ring: 1, against: [0], bin_width: rule, noise: poisson}}
    relation: {type: at_most, bound: 0.0, strict: true}
    tolerance_reason: >-
      The spread of the ring 6.6 < r < 13.2 histogram, less its Poisson noise, below that of the
      shear zone's (rule homogeneous), a sign: the sentence sets Fig. 20(b) against the shear
      zone of the sentence before it; the outer ring's structure is fabric_outer_peaks's.
    freedoms:
      - {name: against, kind: comparison, fixed_by: "A homogenous distribution outside the shear zone as in Fig. 20(b)", at: quantity.args.against, default: [0]}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}
      - {name: statistic, kind: statistic, rule: homogeneous, at: quantity.args.noise, default: poisson, alternatives: [none]}

  - id: fabric_outer_peaks
    claim: 13
    section: "V"
    figure: 20c
    paper: "Near the outer ring, again a very distinct triangular structure occurs"
    quantity: {name: fabric_hist, args: {study: reference, ring: 2, bin_width: rule}}
    relation: {type: peaks_at, positions: [90.0, -30.0, 30.0], tol: 10.0, period: 180.0, min_prominence: 0.1}
    tolerance_reason: "As fabric_shear_zone_peaks."
    freedoms:
      - {name: ring, kind: band, fixed_by: "between r = 13.2 and r = 20"}
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}
      - {name: tolerance, kind: bound, rule: peak_tolerance, at: relation.tol, default: 10.0}
      - {name: prominence, kind: bound, rule: peak_prominence, at: relation.min_prominence, default: 0.1}

  - id: fabric_outer_equal
    claim: 13
    section: "V"
    figure: 20c
    paper: "Near the outer ring, again a very distinct triangular structure occurs, but now, the peaks at −30° and +30° are equal."
    quantity: {name: fabric_asymmetry, args: {study: reference, ring: 2, angle: 30.0, bin_width: rule}}
    relation: {type: within, lo: -0.1, hi: 0.1}
    tolerance_reason: "'Equal' (rule equal_peaks): (h(+30°) − h(−30°)) / sum within ±0.1, heights within a ratio of 1.22."
    freedoms:
      - {name: bins, kind: bins, rule: fabric_bins, at: quantity.args.bin_width, default: rule}
      - name: tolerance
        kind: bound
        rule: equal_peaks
        at: [relation.lo, relation.hi]
        default: [-0.1, 0.1]
        reason: "±0.1 of rule equal_peaks"
        alternatives: [[-0.05, 0.05], [-0.2, 0.2]]

  # ---- 14. Force distribution --------------------------------------------------------------
  - id: force_tail_exponent_fit
    claim: 14
    section: "V"
    figure: 21b
    paper: "The distribution shows a distinct tail for high forces that can be fitted by an exponential function with an exponent between −0.6 f/⟨f⟩ and −1.05 f/⟨f⟩."
    quantity: {name: force_tail_fit, args: {study: reference, x_min: 1.0, x_max: 20.0}}
    relation: {type: within, lo: 0.6, hi: 1.05}
    tolerance_reason: >-
      The paper's two guide lines exp(−0.6x) and exp(−1.05x) bracket its tail: the range is the
      claim, the interval ± 2 fit errors. The window is the paper's (rule force_tail_window).
    freedoms:
      - {name: quantity, kind: quantity, fixed_by: "In Fig. 21 the results for the normal contact forces are shown."}
      - {name: window, kind: window, fixed_by: "we use 600 snapshots taken during one revolution of the inner ring and average over all disks"}
      - name: fit range
        kind: window
        rule: force_tail_window
        at: [quantity.args.x_min, quantity.args.x_max]
        default: [1.0, 20.0]
        alternatives:
          - {label: "fit on [1, 3]", set: {quantity.args.x_min: 1.0, quantity.args.x_max: 3.0}}
          - {label: "fit on [1, 5]", set: {quantity.args.x_min: 1.0, quantity.args.x_max: 5.0}}
          - {label: "fit on [2, 8]", set: {quantity.args.x_min: 2.0, quantity.args.x_max: 8.0}}
          - {label: "fit on [1.5, 20]", set: {quantity.args.x_min: 1.5}}
          - {label: "fit from 1 over the bins within 4 decades of the largest", set: {quantity.args.floor_decades: 4}}
          - {label: "maximum likelihood on every f/⟨f⟩ ≥ 1 (the reduction's)", set: {quantity: {name: force_tail_attr, args: {study: reference}}}}
      - name: contacts
        kind: comparison
        rule: force_contacts
        alternatives:
          - {label: "with the ring and bump contacts", reading: forces_with_walls}

  # ---- 15. Steady state -------------------------------------------------------------------
  - id: steady_reference_shear_zone
    claim: 15
    section: "IV"
    figure: "—"
    paper: "any systematic change in the averaged quantities"
    quantity: {name: block_drift, args: {study: reference, r_range: [0.0, 4.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: >-
      The relative change of the shear-zone v_t over the blocks of whole revolutions after the
      first, along its straight line, at most 10% from first block to last (rule unchanged). An
      equivalence test: the whole interval, seed spread included, must lie inside.
    note: >-
      The OCR is unreadable before "…recognize any systematic change in the averaged quantities"
      (the statement is read as after the first revolution: the averages the paper reports are
      "obtained during the second revolution", and its fabric average starts "after the first
      revolution").
    freedoms:
      - {name: band, kind: band, rule: shear_zone, at: quantity.args.r_range, default: [0.0, 4.0]}
      - {name: bound, kind: bound, rule: unchanged, at: relation.abs_tol, default: 0.1}
      - {name: blocks, kind: window, rule: whole_revolutions, no_alternative: "a block shorter than a revolution is not what the paper averages"}

  - id: steady_reference_far_field
    claim: 15
    section: "IV"
    figure: "—"
    paper: "any systematic change in the averaged quantities"
    quantity: {name: block_drift, args: {study: reference, r_range: [8.0, 18.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: "As steady_reference_shear_zone, for the outer region, where slow creep would show first."
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - {name: bound, kind: bound, rule: unchanged, at: relation.abs_tol, default: 0.1}
      - {name: blocks, kind: window, rule: whole_revolutions, no_alternative: "a block shorter than a revolution is not what the paper averages"}

  - id: steady_base_far_field
    claim: 15
    section: "IV"
    figure: "—"
    paper: "any systematic change in the averaged quantities"
    quantity: {name: block_drift, args: {study: base, r_range: [8.0, 18.0]}}
    relation: {type: close, value: 0.0, abs_tol: 0.1}
    tolerance_reason: "As steady_reference_far_field, for the base run (μ_bottom = 0)."
    note: >-
      The base run is sheared two revolutions, so it has one revolution after the first: NOT
      COMPUTABLE by rule whole_revolutions unless its study is given more (a schedule of six
      revolutions and reduce.steady_blocks cutting them into whole revolutions).
    freedoms:
      - {name: band, kind: band, rule: outer_region, at: quantity.args.r_range, default: [8.0, 18.0]}
      - {name: bound, kind: bound, rule: unchanged, at: relation.abs_tol, default: 0.1}
      - {name: blocks, kind: window, rule: whole_revolutions, no_alternative: "a block shorter than a revolution is not what the paper averages"}

  # ---- Experimental values and an outside source --------------------------------------------
  - id: exp_vt_bimodal_near_wheel
    claim: experiment
    section: "IV C"
    figure: "13"
    paper: "Experimentally, a non-Gaussian but bimodal distribution is measured with two peaks at v_t = 0 and v_t ≈ 0.6."
    quantity: {name: pdf_curve, args: {study: reference, var: pdf_vt, r_pdf: 1}}
    relation: {type: peaks_at, positions: [{experiment: vt_pdf_peak_r1_rest}, {experiment: vt_pdf_peak_r1_moving}], tol: 0.05, min_prominence: 0.1}
    tolerance_reason: >-
      ±0.05: '≈ 0.6' to one figure (rule stated_number); each experimental peak needs a simulated
      maximum within it whose prominence is ≥ 10% of the density's range (rule peak_prominence).
    note: "The paper says its own simulation does not show the peak at rest ('we do not find in the simulation many disks at rest'), so a FAIL here agrees with the paper."
    freedoms:
      - {name: tolerance, kind: bound, rule: stated_number, at: relation.tol, default: 0.05, alternatives: [0.1]}
      - {name: prominence, kind: bound, rule: peak_prominence, at: relation.min_prominence, default: 0.1}
      - {name: ring, kind: position, fixed_by: "r = 1 (next to the shearing wheel)"}

  - id: exp_transition_phi
    claim: experiment
    section: "— (outside source)"
    figure: "15"
    outside:
      source: "D. Howell, R. P. Behringer and C. Veje, Phys. Rev. Lett. 82, 5241 (1999)"
      text: "a continuous transition in a 2-D Couette experiment at packing fraction ≈ 0.776"
      note: "Not cited by the paper; the project sets our transition against it. The value is not checked here against that publication."
    quantity: {name: shear_transition_phi, args: {study: phi, r_range: [0.0, 1.0], threshold: 0.1, top: 0.811}}
    relation: {type: close, value: {experiment: phi_transition}, abs_tol: 0.01, n_sigma: 1}
    tolerance_reason: >-
      Our transition is bracketed by the densest run that does not shear and the next that does
      (rule shears, as phi_0793_shears); its error is half that bracket, counted once (rule
      shear_transition). ±0.01 for the packing-fraction definitions.
    freedoms:
      - name: where
        kind: band
        rule: first_layer
        at: quantity.args.r_range
        default: [0.0, 1.0]
        alternatives:
          - [0.0, 1.5]
          - {label: "at r = 1", set: {quantity.args.r_range: null, quantity.args.at: 1.0}}
      - {name: threshold, kind: bound, rule: shears, at: quantity.args.threshold, default: 0.1}
      - name: against
        kind: comparison
        rule: shears_against
        alternatives:
          - {label: "a tenth of the φ = 0.811 run's first layer", set: {quantity.args.reference: 0.811}}
      - {name: tolerance, kind: bound, rule: shear_transition, at: relation.abs_tol, default: 0.01, alternatives: [0.02]}

  - id: exp_fig4_vt_profile
    claim: experiment
    section: "IV A"
    figure: "4"
    paper: "In the experiment, a strong decay of v_t from the inner ring outwards is observed. … The result of the simulation is qualitatively the same but the velocities are systematically too high."
    quantity: {name: experiment_profile_distance, args: {src: {study: base}, figure: "4"}}
    relation: {type: at_most, bound: 2.0}
    tolerance_reason: "chi ≤ 2: within twice the combined uncertainty on average (data/README.md). The paper expects disagreement for this run."
    note: "No digitised experimental curve exists; NOT COMPUTABLE until paper_checks/data/experiment.csv holds Fig. 4 rows."
    freedoms:
      - {name: bound, kind: bound, rule: profile_distance, at: relation.bound, default: 2.0, no_alternative: "no data to judge; the bound is set when a digitised curve and its uncertainties exist"}

  - id: exp_fig9_vt_profile
    claim: experiment
    section: "IV B"
    figure: "9"
    paper: "μ_bottom = 2×10⁻⁵ which turned out to give the best agreement with the experiment."
    quantity: {name: experiment_profile_distance, args: {src: {study: reference}, figure: "9"}}
    relation: {type: at_most, bound: 2.0}
    tolerance_reason: "As exp_fig4_vt_profile; here the paper claims agreement."
    note: "No digitised experimental curve exists; NOT COMPUTABLE until paper_checks/data/experiment.csv holds Fig. 9 rows."
    freedoms:
      - {name: bound, kind: bound, rule: profile_distance, at: relation.bound, default: 2.0, no_alternative: "no data to judge; the bound is set when a digitised curve and its uncertainties exist"}
