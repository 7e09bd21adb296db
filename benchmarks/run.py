#!/usr/bin/env python3
"""Per-pose timings of mbotlib against pinocchio, measured side by side in one run.

    .venv/bin/python benchmarks/run.py            # full run; exits 1 when a target is missed
    .venv/bin/python benchmarks/run.py --quick    # a smoke run: few repeats, no verdict

Pinocchio is called the way a Python user batches it: a loop over poses, each call giving the
same result as mbotlib's (the tool pose as a 4×4 array from ``forwardKinematics`` +
``updateFramePlacement``, ``computeFrameJacobian``, ``rnea``).  mbotlib is called once on the
``(N, 6)`` batch, and on a ``(6,)`` vector for N = 1.  Each figure is the best of several
repeats, per pose, in microseconds of CPU time, pinocchio first and then mbotlib, taking
turns; a ratio above 1 means mbotlib is faster.  This process only imports the two libraries,
as a user's script does: no process-wide setting.
"""

from __future__ import annotations

import argparse
import sys
import time
import timeit

import numpy as np

SIZES = (1, 10, 100, 1_000, 10_000)
#: (task, N) -> ("ratio", lower bound on pinocchio time / ours) or ("us", upper bound per pose)
TARGETS = {
    ("fkine", 10_000): ("ratio", 4.0), ("jacobian", 10_000): ("ratio", 3.0),
    ("rnea", 10_000): ("ratio", 3.0), ("ikine (8 branches)", 10_000): ("us", 0.7),
    ("fkine", 1): ("ratio", 1.0), ("jacobian", 1): ("ratio", 1.0), ("rnea", 1): ("ratio", 1.0),
    ("ikine (8 branches)", 1): ("us", 10.0),
}


def measure(quick: bool) -> list[dict]:
    """Time every task at every batch size in this process."""
    import pinocchio as pin

    from mbotlib import dynamics, kinematics

    rng = np.random.default_rng(0)
    q = rng.uniform(-np.pi, np.pi, (SIZES[-1], 6))
    qd, qdd = rng.uniform(-2, 2, (2, SIZES[-1], 6))
    poses = kinematics.fkine(q)
    model = dynamics.pinocchio_model()
    data = model.createData()
    tool = model.getFrameId("tool")

    def pin_fk(qs):
        return [(pin.forwardKinematics(model, data, x),
                 pin.updateFramePlacement(model, data, tool).homogeneous) for x in qs]

    def pin_jacobian(qs):
        return [pin.computeFrameJacobian(model, data, x, tool, pin.LOCAL_WORLD_ALIGNED)
                for x in qs]

    def pin_rnea(qs, qds, qdds):
        return [pin.rnea(model, data, a, b, c) for a, b, c in zip(qs, qds, qdds, strict=True)]

    def cases(n: int) -> dict:
        """The timed calls at batch size ``n``: mbotlib once (on a ``(6,)`` vector for
        N = 1), pinocchio in a loop."""
        if n == 1:
            x, xd, xdd, t = q[0], qd[0], qdd[0], poses[0]
        else:
            x, xd, xdd, t = q[:n], qd[:n], qdd[:n], poses[:n]
        return {
            "fkine": (lambda: kinematics.fkine(x, tool=True), lambda: pin_fk(q[:n])),
            "jacobian": (lambda: kinematics.jacobian(x), lambda: pin_jacobian(q[:n])),
            "rnea": (lambda: dynamics.rnea(x, xd, xdd),
                     lambda: pin_rnea(q[:n], qd[:n], qdd[:n])),
            "ikine (8 branches)": (lambda: kinematics.ikine(t), None),
        }

    rows = []
    for n in SIZES:
        for task, (ours, reference) in cases(n).items():
            t_ours, t_ref = best_per_pose(ours, reference, n, quick)
            rows.append({"task": task, "n": n, "ours": t_ours, "pinocchio": t_ref})
    return rows


def best_per_pose(ours, reference, n: int, quick: bool) -> tuple[float, float | None]:
    """Best time per pose [us] of each function, the two timed in turns."""
    budget = 0.002 if quick else 0.02          # seconds per timed repeat
    repeats = 2 if quick else 9
    def seconds(function, number: int) -> float:
        return timeit.timeit(function, number=number, timer=time.process_time) / number

    ours()
    number = max(1, int(budget / max(seconds(ours, 1), 1e-7)))
    best_ours, best_ref = np.inf, np.inf
    for _ in range(repeats):
        if reference is not None:
            best_ref = min(best_ref, seconds(reference, number))
        best_ours = min(best_ours, seconds(ours, number))
    scale = 1e6 / n
    return best_ours * scale, (best_ref * scale if reference is not None else None)


def verdict(row: dict) -> str:
    kind, bound = TARGETS.get((row["task"], row["n"]), (None, None))
    if kind is None:
        return ""
    if kind == "ratio":
        met = row["pinocchio"] / row["ours"] >= bound
        return f"{'met' if met else 'MISSED'} (ratio >= {bound:g})"
    return f"{'met' if row['ours'] <= bound else 'MISSED'} (<= {bound:g} us/pose)"


def report(rows: list[dict], judge: bool) -> int:
    print(f"{'task':<19} {'N':>6} {'pinocchio':>10} {'mbotlib':>9} {'ratio':>6}   target")
    print(f"{'':<19} {'':>6} {'[us/pose]':>10} {'[us/pose]':>9}")
    missed = []
    for row in rows:
        ratio = f"{row['pinocchio'] / row['ours']:6.2f}" if row["pinocchio"] else f"{'':>6}"
        ref = f"{row['pinocchio']:10.3f}" if row["pinocchio"] else f"{'-':>10}"
        target = verdict(row) if judge else ""
        if "MISSED" in target:
            missed.append(f"{row['task']} at N = {row['n']}")
        print(f"{row['task']:<19} {row['n']:>6} {ref} {row['ours']:9.3f} {ratio}   {target}")
    if not judge:
        print("quick run: timings are indicative only, targets not judged")
    elif missed:
        print("targets missed:", "; ".join(missed))
        return 1
    else:
        print("all targets met")
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="few repeats, no verdict")
    args = parser.parse_args(argv)
    return report(measure(args.quick), judge=not args.quick)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
