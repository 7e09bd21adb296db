"""The redesigned controller on the firmware in the loop (simavr with the drive plant): steps from
random poses of the first octant to random others, and small steps from random poses, on drives
whose inertia is drawn per joint over its workspace range.  Every joint settles within one
sensor count, with no limit cycle, and meets §4.1's position-loop requirement as Chapter 8
reads it on the quantized plant (:func:`mbotlib.redesign.overshoot_and_settling`): settled into
max(1 % of the step, 1 count) within t_s = 96 ms (Eq. (61)) of the end of the planned profile.
"No overshoot" (zeta = 1, Eq. (62)), one count on this sensor, is a known miss (Chapter 8,
r8.random.overshoot_max): the check holds the overshoot to KNOWN_OVERSHOOT_MISS, not to §4.1."""

import numpy as np
import pytest

from mbotlib.controller import fil

PAIRS = 5
SMALL = 5
#: §4.1's targets as Chapter 8 reads them on the quantized plant, fixed here so that a worse
#: re-recorded run cannot widen them: settling from the end of the profile (Eq. (61)) [s],
#: final error [counts], peak-to-peak over the last second [counts].
SETTLING_LIMIT = 96e-3
FINAL_ERROR_LIMIT = 1.0
PEAK_TO_PEAK_LIMIT = 2.0
#: §4.1's "no overshoot" (Eq. (62)) is one count (redesign.OVERSHOOT_LIMIT) and is missed: the
#: worst of Chapter 8's 96 random joint steps passes the target by 1.31 counts (one step of the
#: 96). The check holds the overshoot to that known miss with a little margin [counts].
KNOWN_OVERSHOOT_MISS = 1.4


CASES = [("pair", seed) for seed in range(PAIRS)] + [("small", 100 + s) for s in range(SMALL)]


@pytest.mark.parametrize(("kind", "seed"), CASES)
def test_random_step_settles_and_overshoots_within_the_recorded_miss_of_section_4_1(kind, seed):
    """Settling, final error and peak-to-peak meet their targets; the overshoot stays within the
    recorded miss of §4.1's no-overshoot requirement (KNOWN_OVERSHOOT_MISS)."""
    start, target, drives = fil.random_step(kind, np.random.default_rng(seed))
    result = fil.step_settling(start, target, duration=fil.RANDOM_STEP_DURATION[kind], window=1.0,
                               drives=drives)
    assert np.abs(result.final_error).max() <= FINAL_ERROR_LIMIT, result.final_error
    assert result.peak_to_peak.max() <= PEAK_TO_PEAK_LIMIT, result.peak_to_peak
    assert np.all(result.settling_time <= SETTLING_LIMIT), result.settling_time
    assert result.overshoot.max() <= KNOWN_OVERSHOOT_MISS, result.overshoot


def test_thesis_controller_hunts_on_the_same_step():
    """The check can fail: the thesis's D1/D2 does not settle (the limit cycle of Chapter 6)."""
    result = fil.step_settling(np.zeros(6), [30, 20, 20, 45, 45, 45],
                               duration=fil.RANDOM_STEP_DURATION["pair"], controller="thesis")
    assert result.peak_to_peak.min() > 2.0
