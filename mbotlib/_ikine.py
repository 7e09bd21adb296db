"""The closed-form inverse kinematics of Eq. (5)–(26), for :func:`mbotlib.kinematics.ikine`.

The equations are written twice, on purpose: once on arrays for a chunk of poses, once on
Python floats for a single pose, where numpy's per-call cost would be most of the time.  The
two follow the same steps in the same order and are tested against each other.

Both solve only the four branches with ``s_4 >= 0`` (``i4 = 0``) and obtain the other four by
the shoulder flip: branch ``(1, 1 - i5, i2)`` is ``(theta_1 + pi, -theta_2, -theta_3,
-theta_4, ., theta_6)`` of branch ``(0, i5, i2)`` (negating ``s_4`` negates ``s_5`` and the
first two columns of ``{}^0R_3``, and keeps ``s_4 c_5``).  ``theta_6`` of both ``i5`` roots
comes from one ``atan2`` (the root flips the sign of ``c_5``), its cosine and sine from
angle-difference identities.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
N_BRANCHES, N_JOINTS = 8, 6
SINGULAR = 1e-10
#: Poses per chunk of the batched solver (temporaries of 2 * 4096 floats, 64 kB; fastest of
#: 512-4096 measured).
CHUNK = 4096
_SIGNS = np.array([1.0, -1.0])


def solve_batch(t06: Array, a3: float, d5: float) -> Array:
    """All eight branches for each pose of ``t06`` ``(n, 4, 4)``: ``(n, 8, 6)``, NaN where a
    branch does not exist or is singular."""
    n = t06.shape[0]
    out = np.empty((n, N_BRANCHES * N_JOINTS))
    for start in range(0, n, CHUNK):
        _solve_chunk(t06[start:start + CHUNK], a3, d5, out[start:start + CHUNK])
    return out.reshape(n, N_BRANCHES, N_JOINTS)


def _solve_chunk(t06: Array, a3: float, d5: float, out: Array) -> None:
    """Fill ``out`` ``(m, 48)`` for the poses ``t06`` ``(m, 4, 4)``; arrays are ``(m,)`` or
    ``(2, m)``, the first axis the root ``i5`` of Eq. (15)."""
    # Components as contiguous vectors: m[i][j] is element (i, j) of every pose.
    (r00, r01, r02, x), (r10, r11, r12, y), (r20, r21, r22, z) = np.ascontiguousarray(
        t06[:, :3, :].transpose(1, 2, 0))
    # Eq. (5)-(7): the base origin seen from frame 6, {}^6P = -R^T p.
    px, py, pz = -(r00 * x + r10 * y + r20 * z), -(r01 * x + r11 * y + r21 * z), \
        -(r02 * x + r12 * y + r22 * z)
    # Eq. (9)-(15): theta_4 from the shoulder-wrist distance, theta_5 from Pz (s4 >= 0).
    c4 = (px * px + py * py + pz * pz - d5 * d5 - a3 * a3) / (2.0 * d5 * a3)
    reach = np.abs(c4) <= 1.0 + 1e-12
    c4 = np.clip(c4, -1.0, 1.0)
    s4 = np.sqrt(1.0 - c4 * c4)
    s5 = pz / (-a3 * np.maximum(s4, SINGULAR))       # s4 <= SINGULAR is not valid anyway
    valid = reach & (s4 > SINGULAR) & (np.abs(s5) <= 1.0 + 1e-12)
    s5 = np.clip(s5, -1.0, 1.0)
    c5 = np.sqrt(1.0 - s5 * s5)
    # Eq. (16)-(21): theta_6 = atan2(Px, Py) - atan2(a3 s4 c5, d5 + a3 c4), per root of c5.
    k1, k2 = d5 + a3 * c4, a3 * s4 * c5
    base, phi = np.arctan2(px, py), np.arctan2(k2, k1)
    rho, h = np.sqrt(px * px + py * py), np.sqrt(k1 * k1 + k2 * k2)
    with np.errstate(divide="ignore", invalid="ignore"):
        cb, sb = np.where(rho > 0, py / rho, 1.0), np.where(rho > 0, px / rho, 0.0)
        cp, sp = np.where(h > 0, k1 / h, 1.0), np.where(h > 0, k2 / h, 0.0)
    sign = _SIGNS[:, None]
    theta6 = base - sign * phi                                                   # (2, m)
    theta6 = np.where(theta6 > np.pi, theta6 - 2 * np.pi,
                      np.where(theta6 <= -np.pi, theta6 + 2 * np.pi, theta6))
    c6, s6 = cb * cp + sign * (sb * sp), sb * cp - sign * (cb * sp)
    theta5 = np.arctan2(s5, c5)
    c5 = sign * c5
    # {}^0R_3 = {}^0R_6 ({}^3R_6)^T; only its third column and third row are needed, from
    # the rows m0, m1, m2 of {}^3R_6 (functions of theta_4..6).
    m20, m21, m22 = s4 * s6 - c4 * c5 * c6, s4 * c6 + s6 * c4 * c5, s5 * c4
    col0 = r00 * m20 + r01 * m21 + r02 * m22
    col1 = r10 * m20 + r11 * m21 + r12 * m22
    s2 = r20 * m20 + r21 * m21 + r22 * m22
    row0 = r20 * (-s4 * c5 * c6 - s6 * c4) + r21 * (s4 * s6 * c5 - c4 * c6) + r22 * (s4 * s5)
    row1 = r20 * (s5 * c6) - r21 * (s5 * s6) + r22 * c5
    # Eq. (22)-(26): theta_2 (two roots), then theta_1 and theta_3.
    root = np.sqrt(col0 * col0 + col1 * col1)
    # NaN marks a missing branch: added to every angle, it survives the derivations below.
    missing = np.where(valid & (root > SINGULAR), 0.0, np.nan)                  # (2, m)
    theta1 = np.arctan2(-col1, -col0) + missing
    theta2 = np.arctan2(s2, root) + missing
    theta3 = np.arctan2(-row1, row0) + missing
    theta4 = np.arctan2(s4, c4)
    _write(out, theta1, theta2, theta3, theta4 + missing, theta6 + missing,
           np.stack([theta5, reflect(theta5)]) + missing)
    _write(out, plus_pi(theta1), -theta2, -theta3, missing - theta4, theta6 + missing,
           np.stack([reflect(-theta5), -theta5]) + missing, flipped=True)


def _write(out: Array, theta1: Array, theta2: Array, theta3: Array, theta4: Array,
           theta6: Array, theta5: Array, flipped: bool = False) -> None:
    """Both roots ``i2`` of Eq. (24) of the branches ``(0, i5)``, or of their flips
    ``(1, 1 - i5)``, into the columns of ``out``, one strided column at a time (a copy whose
    inner loop runs over the poses).  Negating both atan2 arguments adds pi; negating the
    second reflects about pi/2."""
    twins = (plus_pi(theta1), reflect(theta2), plus_pi(theta3))
    for i5 in (0, 1):
        branch = 4 + 2 * (1 - i5) if flipped else 2 * i5
        for i2, (a1, a2, a3) in enumerate(((theta1, theta2, theta3), twins)):
            column = N_JOINTS * (branch + i2)
            for joint, angle in enumerate((a1, a2, a3, theta4, theta5, theta6)):
                out[:, column + joint] = angle[i5]


def plus_pi(angle):  # noqa: ANN001, ANN201 - arrays or floats
    """``wrap(angle + pi)`` for angles in ``(-pi, pi]``."""
    return np.where(angle > 0, angle - np.pi, angle + np.pi)


def reflect(angle):  # noqa: ANN001, ANN201
    """The other root ``pi - angle`` of a sine, wrapped as Eq. (15) and (24) take it."""
    return np.where(angle > 0, np.pi - angle, -np.pi - angle)


def solve_one(t06: list[list[float]], a3: float, d5: float) -> Array:
    """:func:`solve_batch` for one pose given as nested lists: ``(8, 6)``."""
    (r00, r01, r02, x), (r10, r11, r12, y), (r20, r21, r22, z) = t06[:3]
    px, py, pz = -(r00 * x + r10 * y + r20 * z), -(r01 * x + r11 * y + r21 * z), \
        -(r02 * x + r12 * y + r22 * z)
    c4 = (px * px + py * py + pz * pz - d5 * d5 - a3 * a3) / (2.0 * d5 * a3)
    sqrt, atan2, hypot, pi = math.sqrt, math.atan2, math.hypot, math.pi
    out = [math.nan] * (N_BRANCHES * N_JOINTS)
    reach = abs(c4) <= 1.0 + 1e-12
    c4 = min(1.0, max(-1.0, c4))
    s4 = sqrt(1.0 - c4 * c4)
    if not reach or s4 <= SINGULAR or abs(pz / (-a3 * s4)) > 1.0 + 1e-12:
        return np.fromiter(out, np.float64, N_BRANCHES * N_JOINTS).reshape(N_BRANCHES, N_JOINTS)
    s5 = min(1.0, max(-1.0, pz / (-a3 * s4)))
    c5 = sqrt(1.0 - s5 * s5)
    k1, k2 = d5 + a3 * c4, a3 * s4 * c5
    base, phi, rho, h = atan2(px, py), atan2(k2, k1), hypot(px, py), hypot(k1, k2)
    cb, sb = (py / rho, px / rho) if rho > 0 else (1.0, 0.0)
    cp, sp = (k1 / h, k2 / h) if h > 0 else (1.0, 0.0)
    theta4, theta5 = atan2(s4, c4), atan2(s5, c5)
    # theta_5 per (i4, i5), as reflect() gives the second root (inlined: calls cost here).
    fifth = ((theta5, pi - theta5 if theta5 > 0 else -pi - theta5),
             (-theta5, pi + theta5 if theta5 < 0 else -pi + theta5))
    for i5, g5 in ((0, 1.0), (1, -1.0)):
        theta6 = base - g5 * phi
        theta6 = theta6 - 2 * pi if theta6 > pi else theta6 + 2 * pi if theta6 <= -pi \
            else theta6
        c6, s6, c5b = cb * cp + g5 * sb * sp, sb * cp - g5 * cb * sp, g5 * c5
        m20, m21, m22 = s4 * s6 - c4 * c5b * c6, s4 * c6 + s6 * c4 * c5b, s5 * c4
        col0 = r00 * m20 + r01 * m21 + r02 * m22
        col1 = r10 * m20 + r11 * m21 + r12 * m22
        s2 = r20 * m20 + r21 * m21 + r22 * m22
        row0 = (r20 * (-s4 * c5b * c6 - s6 * c4) + r21 * (s4 * s6 * c5b - c4 * c6)
                + r22 * (s4 * s5))
        row1 = r20 * (s5 * c6) - r21 * (s5 * s6) + r22 * c5b
        root = sqrt(col0 * col0 + col1 * col1)
        if root <= SINGULAR:
            continue
        t1, t2, t3 = atan2(-col1, -col0), atan2(s2, root), atan2(-row1, row0)
        # The shoulder flip and the second root of Eq. (24), plus_pi() and reflect() inlined.
        f1 = t1 - pi if t1 > 0 else t1 + pi
        f2, f3 = -t2, -t3
        t5, f5 = fifth[0][i5], fifth[1][1 - i5]
        k, j = 12 * i5, 24 + 12 * (1 - i5)
        out[k:k + 12] = (t1, t2, t3, theta4, t5, theta6, f1,
                         pi - t2 if t2 > 0 else -pi - t2, t3 - pi if t3 > 0 else t3 + pi,
                         theta4, t5, theta6)
        out[j:j + 12] = (f1, f2, f3, -theta4, f5, theta6, f1 - pi if f1 > 0 else f1 + pi,
                         pi - f2 if f2 > 0 else -pi - f2, f3 - pi if f3 > 0 else f3 + pi,
                         -theta4, f5, theta6)
    return np.fromiter(out, np.float64, N_BRANCHES * N_JOINTS).reshape(N_BRANCHES, N_JOINTS)
