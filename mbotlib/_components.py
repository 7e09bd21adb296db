"""Vectors as three components with constant folding, for the batched kernels.

A component is an ``(N,)`` array or a Python float.  Constant zeros and ones stay floats, so
the sparsity of the MDH structure (zero offsets, twists in {0, ±pi/2}, zero centre-of-mass
coordinates, a base frame that starts as the identity) skips work instead of multiplying by 0
or 1.  Used by :mod:`mbotlib.kinematics` and :mod:`mbotlib.dynamics`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Component = NDArray[np.float64] | float
Vec = tuple[Component, Component, Component]


def exact(value: float) -> float:
    """``value`` with floating-point noise around 0 and ±1 removed (cos(pi/2) -> 0.0)."""
    for target in (0.0, 1.0, -1.0):
        if abs(value - target) < 1e-15:
            return target + 0.0
    return float(value)


def mul(a: Component, b: Component) -> Component:
    for x, y in ((a, b), (b, a)):
        if isinstance(x, float):
            if x == 0.0:
                return 0.0
            if x == 1.0:
                return y
            if x == -1.0:
                return -y
    return a * b


def add(*terms: Component) -> Component:
    kept = [t for t in terms if not (isinstance(t, float) and t == 0.0)]
    if not kept:
        return 0.0
    total = kept[0]
    for t in kept[1:]:
        total = total + t
    return total


def sub(a: Component, b: Component) -> Component:
    if isinstance(b, float) and b == 0.0:
        return a
    if isinstance(a, float) and a == 0.0:
        return -b
    return a - b


def vadd(*vectors: Vec) -> Vec:
    return (add(*(v[0] for v in vectors)), add(*(v[1] for v in vectors)),
            add(*(v[2] for v in vectors)))


def cos_sin(angle: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``cos`` and ``sin`` through the tangent half-angle, ``t = tan(θ/2)``,
    ``cos θ = (1 − t²)/(1 + t²)``, ``sin θ = 2t/(1 + t²)``: one vectorized ``tan`` instead of
    numpy's scalar-path float64 ``cos`` and ``sin`` (several times faster; errors of a few ulp)."""
    t = np.tan(0.5 * angle)
    t2 = t * t
    inverse = 1.0 / (1.0 + t2)
    return (1.0 - t2) * inverse, 2.0 * t * inverse


def vsub(a: Vec, b: Vec) -> Vec:
    return (sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2]))


def scale(c: Component, v: Vec) -> Vec:
    return (mul(c, v[0]), mul(c, v[1]), mul(c, v[2]))


def cross(a: Vec, b: Vec) -> Vec:
    return (sub(mul(a[1], b[2]), mul(a[2], b[1])),
            sub(mul(a[2], b[0]), mul(a[0], b[2])),
            sub(mul(a[0], b[1]), mul(a[1], b[0])))


def matvec(rows: tuple[tuple[float, ...], ...], v: Vec) -> Vec:
    """A constant 3×3 matrix (rows of floats) times ``v``."""
    return tuple(add(*(mul(row[j], v[j]) for j in range(3))) for row in rows)  # type: ignore[return-value]


def dense(c: Component, n: int) -> NDArray[np.float64]:
    """The component as an ``(n,)`` array."""
    return np.full(n, c) if isinstance(c, float) else c


# ----------------------------------------------------------------- kernels by tracing
#
# Running a component computation once on symbolic inputs records it as straight-line code,
# with the constant folding above already applied.  The compiled kernel then runs on (N,)
# arrays for a batch, or on Python floats for one pose, with no per-operation overhead.


class _Tape:
    def __init__(self) -> None:
        self.lines: list[tuple[str, str, tuple[str, ...]]] = []

    def emit(self, template: str, *operands: object) -> Symbol:
        name = f"t{len(self.lines)}"
        refs = tuple(o.name for o in operands if isinstance(o, Symbol))
        self.lines.append((name, template.format(*(_ref(o) for o in operands)), refs))
        return Symbol(self, name)


def _ref(value: object) -> str:
    return value.name if isinstance(value, Symbol) else repr(float(value))  # type: ignore[arg-type]


class Symbol:
    """A traced value; arithmetic on it appends a line to its tape."""

    __slots__ = ("tape", "name")

    def __init__(self, tape: _Tape, name: str) -> None:
        self.tape, self.name = tape, name

    def __mul__(self, other: object) -> Symbol:
        return self.tape.emit("{} * {}", self, other)

    def __rmul__(self, other: object) -> Symbol:
        return self.tape.emit("{} * {}", other, self)

    def __add__(self, other: object) -> Symbol:
        return self.tape.emit("{} + {}", self, other)

    def __radd__(self, other: object) -> Symbol:
        return self.tape.emit("{} + {}", other, self)

    def __sub__(self, other: object) -> Symbol:
        return self.tape.emit("{} - {}", self, other)

    def __rsub__(self, other: object) -> Symbol:
        return self.tape.emit("{} - {}", other, self)

    def __neg__(self) -> Symbol:
        return self.tape.emit("-{}", self)


def trace(function, n_inputs: int):  # noqa: ANN001, ANN201
    """Compile ``function(*inputs) -> sequence of components`` into a straight-line kernel.

    The kernel takes ``n_inputs`` positional components and returns the output tuple (floats
    for constant outputs).  Temporaries are deleted after their last use.
    """
    tape = _Tape()
    inputs = [Symbol(tape, f"x{i}") for i in range(n_inputs)]
    outputs = list(function(*inputs))
    needed = {o.name for o in outputs if isinstance(o, Symbol)}
    last_use: dict[str, int] = {}
    for index, (_, _, refs) in enumerate(tape.lines):
        for ref in refs:
            last_use[ref] = index
    body = []
    for index, (name, expression, refs) in enumerate(tape.lines):
        body.append(f"    {name} = {expression}")
        dead = [r for r in refs if last_use[r] == index and r not in needed and r.startswith("t")]
        if dead:
            body.append(f"    del {', '.join(sorted(set(dead)))}")
    result = ", ".join(_ref(o) for o in outputs)
    source = (f"def kernel({', '.join(s.name for s in inputs)}):\n" + "\n".join(body)
              + f"\n    return ({result},)\n")
    namespace: dict[str, object] = {}
    exec(compile(source, "<mbotlib kernel>", "exec"), namespace)  # noqa: S102 - generated here
    kernel = namespace["kernel"]
    kernel.source = source  # type: ignore[attr-defined]
    return kernel
