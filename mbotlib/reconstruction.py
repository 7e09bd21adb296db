"""The lost cells of Table 2.1, and the evidence that fixes them (``data/reconstructed.yaml``).

The extracted thesis keeps only ``a_3`` of Table 2.1's lengths.  ``d_5`` (elbow to wrist) is
fixed by three published results, each a function of ``d_5`` solved for it:

* :func:`straight_arm_gravity`: the maximum joint-2 gravity torque "as the arm is reached out
  horizontally" (§2.8.3, Fig. 2.3);
* :func:`mean_link2_inertia`: the mean ``M_22`` of §4.1.3 over the first-octant workspace;
* :func:`d5_lower_bound`: the reach ``a_3 + d_5`` needed for the Table 6.1 landmarks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .dynamics import gravity_torque, mean_joint_inertia
from .kinematics import MDHModel, mbot
from .workspace import joint_sweep

#: The range searched for ``d_5`` [m]: a hand-sized arm (Fig. 5.2).
D5_BRACKET = (0.02, 0.12)


def with_d5(d5: float, model: MDHModel | None = None) -> MDHModel:
    """``model`` (default :func:`mbotlib.kinematics.mbot`) with ``d_5`` [m] replaced."""
    model = model or mbot()
    d = model.d.copy()
    d[4] = d5
    return replace(model, d=d)


def straight_arm_gravity(d5: float, model: MDHModel | None = None) -> float:
    """max ``|τ_2|`` [N m] of ``G(q)`` (Eq. (36)) over the straight arm swept in ``q_2``
    (:func:`mbotlib.dynamics.joint_sweep`), with this ``d_5`` (§2.8.3)."""
    straight = joint_sweep(2)
    return float(np.abs(gravity_torque(straight, with_d5(d5, model))[:, 1]).max())


def mean_link2_inertia(d5: float, model: MDHModel | None = None) -> float:
    """The mean ``M_22`` [kg m²] over the first-octant workspace (§4.1.3) with this ``d_5``."""
    return mean_joint_inertia(2, kin=with_d5(d5, model))


def solve_d5(evidence: Callable[[float], float], printed: float,
             bracket: tuple[float, float] = D5_BRACKET) -> float:
    """The ``d_5`` [m] within ``bracket`` at which ``evidence(d_5)`` equals ``printed``."""
    low, high = (evidence(b) - printed for b in bracket)
    if low * high > 0:
        raise ValueError(f"no d5 in {bracket} m gives {printed:g}: the evidence spans "
                         f"{low + printed:g} .. {high + printed:g}")
    return float(brentq(lambda d5: evidence(d5) - printed, *bracket))


def d5_lower_bound(points: ArrayLike, model: MDHModel | None = None) -> float:
    """The least ``d_5`` [m] whose reach ``a_3 + d_5`` contains every wrist point ``(N, 3)``
    [m] (the tool transform is a pure rotation, so the wrist is the tool point)."""
    model = model or mbot()
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    return float(np.linalg.norm(points, axis=1).max() - model.a3)
