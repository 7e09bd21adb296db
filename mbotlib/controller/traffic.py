"""Hostile serial traffic for the controller: the randomised load under which the firmware's
tick and safety figures are measured (``tests/test_firmware_safety.py``, the Chapter 5 notebook).

:func:`hostile_script` mixes every command of Appendix C and its extensions (in and out of the
limits), malformed lines, random bytes, the real-time bytes anywhere (also in the middle of a
line) and status queries, as chunks for :func:`mbotlib.controller.sim.run_script`.
"""

from __future__ import annotations

import numpy as np

from . import protocol

LIMITS_DEG = (np.zeros(protocol.JOINTS), np.array([90.0, 45.0, 45.0, 90.0, 90.0, 90.0]))
_REALTIME = (protocol.STOP, protocol.RESUME, protocol.RESET)
_MALFORMED = (
    "G1 a1e3 b0 c0;",
    "G1 15;",
    "G8;",
    "G5 a1;",
    "G1 a1 a2 c3;",
    "G1 a1 b2;",
    "G4 a7 b1;",
    "G4 a1.5 b2;",
    "G0" + " " * 120 + ";",
    "G0\n",
    "?x;",
    "G999;",
    "G1 a99999999999 b0 c0;",
    "G7 a1 b1 c1 d1 e1 f1 g0.1;",
)


def _angles(rng: np.random.Generator, spill: float) -> np.ndarray:
    lower, upper = LIMITS_DEG
    return rng.uniform(lower - spill, upper + spill)


def _command(rng: np.random.Generator) -> str:
    kind = int(rng.integers(0, 9))
    spill = 10.0 if rng.random() < 0.2 else 0.0  # some targets beyond the limits
    if kind == 0:
        return protocol.help_command()
    if kind == 1:
        return protocol.base_joints_command(*_angles(rng, spill)[:3])
    if kind == 2:
        return protocol.upper_joints_command(*_angles(rng, spill)[3:])
    if kind == 3:
        return protocol.all_joints_command(_angles(rng, spill))
    if kind == 4:
        joint = int(rng.integers(1, protocol.JOINTS + 1))
        return protocol.one_joint_command(joint, _angles(rng, spill)[joint - 1])
    if kind == 5:
        return protocol.show_offsets_command()
    if kind == 6:
        return protocol.write_offset_command(
            int(rng.integers(1, protocol.JOINTS + 1)), float(rng.uniform(-2, 2))
        )
    if kind == 7:
        return protocol.segment_command(
            _angles(rng, spill), float(rng.uniform(0.005, 0.5)), more=bool(rng.random() < 0.5)
        )
    return protocol.STATUS_QUERY


def _garbage(rng: np.random.Generator) -> str:
    size = int(rng.integers(1, 60))
    return bytes(rng.integers(0, 256, size, dtype=np.uint8)).decode("latin-1")


def hostile_script(rng: np.random.Generator, count: int) -> list[str]:
    """``count`` chunks of hostile traffic, then a resume, a reset and a status query."""
    chunks = []
    for _ in range(count):
        roll = rng.random()
        if roll < 0.45:
            text = _command(rng)
        elif roll < 0.6:
            text = protocol.STATUS_QUERY
        elif roll < 0.75:
            text = _MALFORMED[int(rng.integers(0, len(_MALFORMED)))]
        elif roll < 0.85:
            text = _garbage(rng)
        else:
            text = _REALTIME[int(rng.integers(0, 3))].decode("latin-1")
        if rng.random() < 0.2:  # a real-time byte in the middle of the line
            at = int(rng.integers(0, len(text) + 1))
            byte = _REALTIME[int(rng.integers(0, 3))].decode("latin-1")
            text = text[:at] + byte + text[at:]
        chunks.append(text + ("\n" if rng.random() < 0.7 else ""))
    return chunks + ["~\n", "\x18\n", protocol.STATUS_QUERY + "\n"]


#: The seeds and length of the hostile traffic under which the tick figures are measured.
TICK_SEEDS = tuple(range(400, 406))
TICK_CHUNKS = 120


def tick_under_hostile_traffic(
    seeds: tuple[int, ...] = TICK_SEEDS, count: int = TICK_CHUNKS, controller: str = "redesign"
) -> tuple[dict[str, float], list]:
    """The control tick over one deterministic harness run per seed of :func:`hostile_script`
    (``count`` chunks each) on the firmware built with ``controller``'s gains: the worst of
    every figure of :func:`mbotlib.controller.sim.tick_us` (the least period and margin, the
    greatest period and durations, the mean of the means), and the runs."""
    from .sim import run_script

    runs = [
        run_script(
            hostile_script(np.random.default_rng(seed), count),
            quiet_ms=5,
            timeout=120,
            controller=controller,
        )
        for seed in seeds
    ]
    figures = [run.tick_us() for run in runs]
    combined = {}
    for key in figures[0]:
        values = [f[key] for f in figures]
        if key.endswith("_mean"):
            combined[key] = float(np.mean(values))
        elif key.endswith("_min"):
            combined[key] = float(min(values))
        else:
            combined[key] = float(max(values))
    return combined, runs
