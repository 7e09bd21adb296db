"""Numbers only: a numeric string, None or another non-number given where the library takes
numbers is refused with a TypeError naming the argument, in every public function that takes
angles, poses or points (``np.asarray(x, dtype=float)`` turned ``"0.5"`` into 0.5 silently)."""

import numpy as np
import pytest

from mbotlib import (
    dynamics,
    kinematics,
    registration,
    resolved_rate,
    trajectory,
    transforms,
    workspace,
)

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
    "transforms.is_rigid_transform": lambda bad: transforms.is_rigid_transform([bad[:4]] * 4),
    "registration.svd_register": lambda bad: registration.svd_register([bad[:3]] * 4, np.eye(3)),
    "registration.tre": lambda bad: registration.tre(np.eye(4), np.eye(4), [bad[:3]]),
    "registration.rotation_error": lambda bad: registration.rotation_error([bad[:3]] * 3,
                                                                           np.eye(3)),
    "registration.expected_tre": lambda bad: registration.expected_tre(np.eye(3) * 0.01,
                                                                       [bad[:3]], 1e-3),
    "resolved_rate.helix": lambda bad: resolved_rate.helix(bad[:3], 0.01, 0.01, 1.0, [0.0]),
}


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("bad", BAD, ids=["numeric strings", "None"])
def test_a_non_number_is_refused(name, bad):
    # (registration refuses its point sets with its own error, as it does any bad point set)
    error = registration.RegistrationError if name == "registration.svd_register" else TypeError
    with pytest.raises(error, match="must hold numbers|must be an array of numbers"):
        CALLS[name](bad)


def test_trajectories_name_the_argument_that_is_not_a_number():
    with pytest.raises(TypeError, match="thetaf must hold numbers"):
        trajectory.cubic(Q, ["0.1"] * 6, 1.0, [0.5])
    with pytest.raises(TypeError, match="thetadd0 must hold numbers"):
        trajectory.quintic(Q, Q, 1.0, [0.5], thetadd0="0")


def test_mass_matrix_names_a_wrong_shape():
    with pytest.raises(ValueError, match=r"q must have shape \(6,\) or \(N, 6\), got \(5,\)"):
        dynamics.mass_matrix([0.1] * 5)
