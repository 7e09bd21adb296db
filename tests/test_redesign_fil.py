"""The redesigned controller on the firmware in the loop (simavr with the drive plant): steps from
random poses of the first octant to random others settle within one sensor count on every joint,
with no limit cycle, on drives whose inertia is drawn per joint over its workspace range."""

import numpy as np
import pytest

from mbotlib import redesign
from mbotlib.controller import fil
from mbotlib.kinematics import mbot

PAIRS = 8
DURATION = 2.5  # simulated [s]: the longest step (90 deg, profiled at 3.5 rad/s and 15 rad/s^2:
#                 0.68 s), its settling, and the second of rest that is measured


@pytest.mark.parametrize("seed", range(PAIRS))
def test_random_step_settles_within_one_count_without_limit_cycle(seed):
    rng = np.random.default_rng(seed)
    kin = mbot()
    lower, upper = np.degrees(kin.lower), np.degrees(kin.upper)
    start, target = (np.round(rng.uniform(lower, upper), 3) for _ in range(2))
    result = fil.step_settling(start, target, duration=DURATION, window=1.0,
                               drives=[redesign.random_drive(j, rng) for j in range(1, 7)])
    assert np.abs(result.final_error).max() <= 1.0, result
    assert result.peak_to_peak.max() <= 2.0, result


def test_thesis_controller_hunts_on_the_same_step():
    """The check can fail: the thesis's D1/D2 does not settle (the limit cycle of Chapter 6)."""
    result = fil.step_settling(np.zeros(6), [30, 20, 20, 45, 45, 45], duration=DURATION,
                               controller="thesis")
    assert result.peak_to_peak.min() > 2.0
