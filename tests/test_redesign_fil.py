"""The redesigned controller on the firmware in the loop (simavr with the drive plant): steps from
random poses of the first octant to random others settle within one sensor count on every joint,
with no limit cycle, on drives whose inertia is drawn per joint over its workspace range."""

import numpy as np
import pytest

from mbotlib import redesign
from mbotlib.controller import fil
from mbotlib.drive import Drive, identified_parameters
from mbotlib.kinematics import mbot

PAIRS = 8
DURATION = 2.5  # simulated [s]: the longest step (90 deg at 7.6 rad/s) and a second of rest


def _random_drives(rng):
    """The identified drive (Table 5.1) with, per joint, an inertia drawn uniformly over that
    joint's first-octant range (the harness's default is the mean M_22 on every joint)."""
    p = identified_parameters()
    return [Drive(p, rng.uniform(*redesign.joint_inertia_range(joint))) for joint in range(1, 7)]


@pytest.mark.parametrize("seed", range(PAIRS))
def test_random_step_settles_within_one_count_without_limit_cycle(seed):
    rng = np.random.default_rng(seed)
    kin = mbot()
    lower, upper = np.degrees(kin.lower), np.degrees(kin.upper)
    start, target = (np.round(rng.uniform(lower, upper), 3) for _ in range(2))
    result = fil.step_settling(start, target, duration=DURATION, window=1.0,
                               drives=_random_drives(rng))
    assert np.abs(result.final_error).max() <= 1.0, result
    assert result.peak_to_peak.max() <= 2.0, result


def test_thesis_controller_hunts_on_the_same_step():
    """The check can fail: the thesis's D1/D2 does not settle (the limit cycle of Chapter 6)."""
    result = fil.step_settling(np.zeros(6), [30, 20, 20, 45, 45, 45], duration=DURATION,
                               controller="thesis")
    assert result.peak_to_peak.min() > 2.0
