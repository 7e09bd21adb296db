"""The redesigned controller on the firmware in the loop (simavr with the drive plant): steps from
random poses of the first octant to random others, and small steps from random poses, on drives
whose inertia is drawn per joint over its workspace range.  Every joint settles within one
sensor count, with no limit cycle, and meets §4.1's position-loop requirement as Chapter 8
reads it on the quantized plant (:func:`mbotlib.redesign.overshoot_and_settling`): settled into
max(1 % of the step, 1 count) within t_s = 96 ms (Eq. (61)) of the end of the planned profile.
"No overshoot" (zeta = 1, Eq. (62)), one count on this sensor, is missed by up to a third of a
count at the end of profiled moves (Chapter 8): the check is OVERSHOOT_BOUND, the recorded worst."""

import numpy as np
import pytest

from mbotlib import claims, redesign, results
from mbotlib.controller import fil

PAIRS = 5
SMALL = 5
#: The overshoot the redesign is held to [counts]: the requirement is one count
#: (redesign.OVERSHOOT_LIMIT), which a joint can pass by a third of a count at the end of a
#: profiled move; the bound is the worst of the Chapter 8 notebook's random steps as recorded
#: (r8.random.overshoot_max, "misses") and its regression bound.
_RECORDED = results.load_results()["r8.random.overshoot_max"]
OVERSHOOT_BOUND = max(redesign.OVERSHOOT_LIMIT, _RECORDED.ours + _RECORDED.regression["abs"])


CASES = [("pair", seed) for seed in range(PAIRS)] + [("small", 100 + s) for s in range(SMALL)]


@pytest.mark.parametrize(("kind", "seed"), CASES)
def test_random_step_meets_the_targets_and_section_4_1(kind, seed):
    start, target, drives = fil.random_step(kind, np.random.default_rng(seed))
    result = fil.step_settling(start, target, duration=fil.RANDOM_STEP_DURATION[kind], window=1.0,
                               drives=drives)
    settling_limit = claims.get("ch4.req.settling_outer").ours * 1e-3  # Eq. (61)
    assert np.abs(result.final_error).max() <= 1.0, result.final_error
    assert result.peak_to_peak.max() <= 2.0, result.peak_to_peak
    assert np.all(result.settling_time <= settling_limit), result.settling_time
    assert result.overshoot.max() <= OVERSHOOT_BOUND, result.overshoot


def test_thesis_controller_hunts_on_the_same_step():
    """The check can fail: the thesis's D1/D2 does not settle (the limit cycle of Chapter 6)."""
    result = fil.step_settling(np.zeros(6), [30, 20, 20, 45, 45, 45],
                               duration=fil.RANDOM_STEP_DURATION["pair"], controller="thesis")
    assert result.peak_to_peak.min() > 2.0
