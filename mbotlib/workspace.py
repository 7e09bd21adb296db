"""Workspace analysis (§2.1, §6.1.2): reachable lattices and whether an envelope fits in them;
the one-joint sweeps of the loading plots (§2.8)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .kinematics import MDHModel, fkine, mbot, wrist_position_reachable

Array = NDArray[np.float64]


@dataclass(frozen=True)
class ReachableLattice:
    """Wrist positions on a regular lattice, and which are reachable within the joint limits."""

    axes: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]
    spacing: float
    reachable: NDArray[np.bool_]

    def boxes_that_fit(self, size: ArrayLike) -> NDArray[np.float64]:
        """Centres ``(K, 3)`` [m] of the axis-aligned boxes of ``size`` [m] (on lattice-aligned
        positions) whose lattice points are all reachable."""
        counts = np.rint(np.asarray(size, dtype=float) / self.spacing).astype(int) + 1
        if np.any(counts > self.reachable.shape):
            return np.zeros((0, 3))
        c = np.pad(self.reachable.astype(np.int64), ((1, 0), (1, 0), (1, 0)))
        c = c.cumsum(0).cumsum(1).cumsum(2)
        nx, ny, nz = counts
        total = (c[nx:, ny:, nz:] - c[:-nx, ny:, nz:] - c[nx:, :-ny, nz:] - c[nx:, ny:, :-nz]
                 + c[:-nx, :-ny, nz:] + c[:-nx, ny:, :-nz] + c[nx:, :-ny, :-nz]
                 - c[:-nx, :-ny, :-nz])
        corners = np.argwhere(total == nx * ny * nz)
        origin = np.array([axis[0] for axis in self.axes])
        return origin + (corners + (counts - 1) / 2) * self.spacing

    def largest_cube(self) -> float:
        """Side [m] of the largest lattice-aligned cube whose lattice points are all reachable."""
        side = 0.0
        while len(self.boxes_that_fit([side + self.spacing] * 3)):
            side += self.spacing
        return side


def reachable_lattice(model: MDHModel | None = None, spacing: float = 0.0025,
                      samples: int = 91, seed: int = 0) -> ReachableLattice:
    """Sample the wrist workspace within the model's joint limits on a lattice of ``spacing``.

    The lattice spans the bounding box of FK samples of the joint box, plus one spacing; each
    point is classified by :func:`~mbotlib.kinematics.wrist_position_reachable`.
    """
    model = model or mbot()
    rng = np.random.default_rng(seed)
    q = model.lower + rng.random((20_000, 6)) * (model.upper - model.lower)
    points = fkine(q, model)[:, :3, 3]
    low, high = points.min(axis=0) - spacing, points.max(axis=0) + spacing
    axes = tuple(np.arange(lo, hi + spacing / 2, spacing) for lo, hi in zip(low, high, strict=True))
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    reachable = wrist_position_reachable(grid, model, samples=samples)
    return ReachableLattice(axes=axes, spacing=spacing, reachable=reachable)  # type: ignore[arg-type]


#: The joint range of the gravity and inertia loading plots of §2.8 (Figs 2.3, 2.4): ±2π/3.
LOADING_RANGE = 2 * math.pi / 3


def joint_sweep(joint: int, base: ArrayLike | None = None, samples: int = 241,
                limit: float = LOADING_RANGE) -> Array:
    """Poses ``(samples, 6)``: ``base`` (default the straight arm, ``q = 0``) with joint
    ``joint`` (1..6) swept over ``[-limit, limit]``, as the loading plots of §2.8.3 sweep
    it ("as the arm is reached out horizontally": the straight arm swept in ``q_2``)."""
    if not 1 <= joint <= 6:
        raise ValueError(f"joint must be 1 to 6, got {joint!r}")
    poses = np.tile(np.zeros(6) if base is None else np.asarray(base, dtype=float),
                    (samples, 1))
    poses[:, joint - 1] = np.linspace(-limit, limit, samples)
    return poses
