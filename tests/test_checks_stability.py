"""paper_checks.stability: the chance that two independent runs give a check different verdicts.

Pinned against what follows from the normal distribution: at its bound a check disagrees with
probability 1 − (0.954² + 2·0.0228²) ≈ 0.089 whatever the seeds; far from it, never; between,
less the more seeds."""
import numpy as np
import pytest

from paper_checks import checker, stability
from paper_checks.values import Profile, ProfilePair, Scalar, Series
from paper_checks.relations import RELATIONS

AT_BOUND = 1 - (0.9545 ** 2 + 2 * 0.02275 ** 2)


def _mm(value, err, relation="at_most", counts=(4,), **params):
    return checker.Measurement(Scalar(value, err), RELATIONS[relation], 2.0, {"bound": 1.0, **params},
                               list(counts), None)


def _disagree(mm, f, draws=20000):
    rng = np.random.default_rng(7)
    return stability.disagreement(stability.verdict_probabilities(mm, f, draws, rng))


def test_a_check_on_its_bound_disagrees_nine_percent_at_any_seed_count():
    mm = _mm(1.0, 0.1)
    for f in (0.5, 1, 16):
        assert _disagree(mm, f) == pytest.approx(AT_BOUND, abs=0.01)


def test_a_check_far_from_its_bound_never_disagrees():
    assert _disagree(_mm(0.0, 0.1), 1) == 0.0


def test_more_seeds_settle_a_check_two_errors_from_its_bound():
    mm = _mm(0.8, 0.1)
    d = [_disagree(mm, f) for f in (0.5, 1, 4, 16)]
    # at f = 1 the truth lies 2 errors from the bound: PASS half the time, else INCONCLUSIVE,
    # the most two runs can disagree; fewer seeds make INCONCLUSIVE likely, more make PASS sure
    assert d[1] == pytest.approx(0.5, abs=0.02)
    assert d[0] == pytest.approx(0.40, abs=0.02)
    assert d[2] == pytest.approx(0.045, abs=0.01)
    assert d[3] < 0.001


def test_a_run_with_more_seeds_reports_smaller_errors():
    rng = np.random.default_rng(1)
    draws = [stability.scattered(Scalar(1.0, 0.2), 4, rng) for _ in range(4000)]
    assert all(d.err == pytest.approx(0.1) for d in draws)
    assert np.std([d.value for d in draws]) == pytest.approx(0.1, rel=0.05)


def test_a_grid_resolution_is_not_scattered():
    m = Scalar(0.8, 0.01, resolution=True)
    assert stability.scattered(m, 4, np.random.default_rng(1)) is m


def test_a_series_scatters_each_value_by_its_own_error():
    rng = np.random.default_rng(2)
    draws = np.array([stability.scattered(Series([0.0, 5.0], [0.1, 0.0], ["a", "b"]), 1, rng).values
                      for _ in range(4000)])
    assert np.std(draws[:, 0]) == pytest.approx(0.1, rel=0.05)
    assert np.all(draws[:, 1] == 5.0)


def test_both_curves_of_a_pair_and_a_profile_scatter_by_their_errors_over_root_f():
    rng = np.random.default_rng(3)
    x = np.array([0.0, 1.0])
    pair = ProfilePair(x, np.zeros(2), np.ones(2), np.full(2, 0.2), np.full(2, 0.4))
    draws = [stability.scattered(pair, 4, rng) for _ in range(4000)]
    assert np.std([d.y1[0] for d in draws]) == pytest.approx(0.1, rel=0.05)
    assert np.std([d.y2[1] for d in draws]) == pytest.approx(0.2, rel=0.05)
    assert np.allclose(draws[0].err2, 0.2)
    one_sided = stability.scattered(ProfilePair(x, np.zeros(2), np.ones(2), None, np.full(2, 0.4)), 4, rng)
    assert np.all(one_sided.y1 == 0.0)
    prof = [stability.scattered(Profile(x, np.zeros(2), np.full(2, 0.3)), 9, rng).y[1] for _ in range(4000)]
    assert np.std(prof) == pytest.approx(0.1, rel=0.05)


def test_the_expected_number_is_the_sum_over_checks():
    recs = [{"by_factor": {"1.0": {"disagree": 0.1}}}, {"by_factor": {"1.0": {"disagree": 0.3}}}, {"by_factor": {}}]
    e, p_all = stability.expected_differences(recs, 1.0)
    assert e == pytest.approx(0.4)
    assert p_all == pytest.approx(0.9 * 0.7)


def test_analyse_judges_each_draw_with_the_checks_own_relation(tmp_path):
    from test_checks_steady import DEFAULTS, _claim, _world
    res = _world(tmp_path, [-0.3, -0.28, -0.32, -0.3])
    doc = {"defaults": DEFAULTS, "claims": [_claim()]}
    rec = stability.analyse(doc, res, [0.5, 1.0], 200)[0]
    assert rec["verdict"] == "FAIL" and rec["seeds"] == [4, 4]
    assert rec["by_factor"]["1.0"]["p"]["FAIL"] == 1.0
    assert rec["by_factor"]["1.0"]["disagree"] == 0.0


def test_a_claim_is_reproduced_only_when_every_check_passes():
    p = lambda ps, pi, pf: {"p": {"PASS": ps, "INCONCLUSIVE": pi, "FAIL": pf, "NOT COMPUTABLE": 0.0}}
    recs = [{"claim": 4, "by_factor": {"1.0": p(0.5, 0.5, 0.0)}},
            {"claim": 4, "by_factor": {"1.0": p(0.8, 0.1, 0.1)}},
            {"claim": 5, "by_factor": {"1.0": p(0.0, 0.0, 1.0)}}]
    c = stability.claim_probabilities(recs, 1.0)
    assert c["4"] == pytest.approx({"PASS": 0.4, "FAIL": 0.1, "INCONCLUSIVE": 0.5})
    assert c["5"]["FAIL"] == 1.0
    e, p_all = stability.expected_claim_differences(recs, 1.0)
    assert e == pytest.approx(1 - (0.4 ** 2 + 0.1 ** 2 + 0.5 ** 2))
