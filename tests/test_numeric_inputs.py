"""Numbers only: a numeric string, None or another non-number given where the library takes
numbers is refused with a TypeError naming the argument, in every public function that takes
angles, poses or points (``np.asarray(x, dtype=float)`` turned ``"0.5"`` into 0.5 silently)."""

import numpy as np
import pytest

from mbotlib import dynamics, kinematics, trajectory, transforms, workspace

Q = [0.1] * 6
BAD = (["0.1"] * 6, [None] * 6)

CALLS = {
    "transforms.rot_x": lambda bad: transforms.rot_x(bad),
    "transforms.rot_y": lambda bad: transforms.rot_y(bad),
    "transforms.rot_z": lambda bad: transforms.rot_z(bad),
    "transforms.wrap_angle": lambda bad: transforms.wrap_angle(bad),
    "transforms.rp_to_trans": lambda bad: transforms.rp_to_trans(np.eye(3), bad[:3]),
    "transforms.trans_inv": lambda bad: transforms.trans_inv(np.array(bad[:4] * 4).reshape(4, 4)),
    "transforms.transform_points": lambda bad: transforms.transform_points(np.eye(4), bad[:3]),
    "kinematics.link_transform": lambda bad: kinematics.link_transform(0.0, 0.0, 0.0, bad),
    "kinematics.within_limits": lambda bad: kinematics.within_limits(bad),
    "kinematics.nearest_solution": lambda bad: kinematics.nearest_solution([Q] * 8, bad),
    "dynamics.gravity_torque": lambda bad: dynamics.gravity_torque(bad),
    "dynamics.mass_matrix": lambda bad: dynamics.mass_matrix(bad),
    "dynamics.coriolis_torque": lambda bad: dynamics.coriolis_torque(Q, bad),
    "workspace.wrist_position_reachable": lambda bad: workspace.wrist_position_reachable(bad[:3]),
    "trajectory.cubic": lambda bad: trajectory.cubic(bad, Q, 1.0, [0.5]),
    "trajectory.quintic": lambda bad: trajectory.quintic(Q, Q, 1.0, bad),
}


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("bad", BAD, ids=["numeric strings", "None"])
def test_a_non_number_is_refused(name, bad):
    with pytest.raises(TypeError, match="must hold numbers"):
        CALLS[name](bad)


def test_mass_matrix_names_a_wrong_shape():
    with pytest.raises(ValueError, match=r"q must have shape \(6,\) or \(N, 6\), got \(5,\)"):
        dynamics.mass_matrix([0.1] * 5)
