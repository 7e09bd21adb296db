"""Vectors as three components with constant folding, for the batched kernels.

A component is an ``(N,)`` array or a Python float.  Constant zeros and ones stay floats, so
the sparsity of the MDH structure (zero offsets, twists in {0, ±pi/2}, zero centre-of-mass
coordinates, a base frame that starts as the identity) skips work instead of multiplying by 0
or 1.  Used by :mod:`mbotlib.kinematics` and :mod:`mbotlib.dynamics`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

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


def vsub(a: Vec, b: Vec) -> Vec:
    return (sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2]))


def scale(c: Component, v: Vec) -> Vec:
    return (mul(c, v[0]), mul(c, v[1]), mul(c, v[2]))


def cross(a: Vec, b: Vec) -> Vec:
    return (sub(mul(a[1], b[2]), mul(a[2], b[1])),
            sub(mul(a[2], b[0]), mul(a[0], b[2])),
            sub(mul(a[0], b[1]), mul(a[1], b[0])))


def matvec(rows: Sequence[Sequence[float]], v: Vec) -> Vec:
    """A constant 3×3 matrix (rows of floats) times ``v``."""
    return tuple(add(*(mul(row[j], v[j]) for j in range(3))) for row in rows)  # type: ignore[return-value]


def dense(c: Component, n: int) -> NDArray[np.float64]:
    """The component as an ``(n,)`` array."""
    return np.full(n, c) if isinstance(c, float) else c


# ----------------------------------------------------------------- kernels by tracing
#
# Running a component computation once on symbolic inputs records it as straight-line code,
# with the constant folding above already applied.  The tape keeps signs aside (a negation
# costs nothing; ``a + (-b)`` is recorded as ``a - b``) and records each distinct product or
# sum once.  One tape gives two kernels: plain Python on floats for one pose, and numpy on
# chunks of a batch, each operation writing into a preallocated work row (``ufunc(a, b, out)``),
# so that a batch of any size allocates nothing per operation and stays in cache.

#: Poses per chunk of a batched kernel (a work row of 16 kB; fastest of 512-4096 measured).
CHUNK = 2048

_OPS = {"+": "add", "-": "subtract", "*": "multiply"}


class _Tape:
    def __init__(self) -> None:
        self.lines: list[tuple[str, str, str, str]] = []   # (name, op, left, right)
        self.memo: dict[tuple[str, ...], str] = {}

    def emit(self, op: str, left: str, right: str) -> str:
        key = (op, *sorted((left, right))) if op in "+*" else (op, left, right)
        if key not in self.memo:
            self.memo[key] = f"t{len(self.lines)}"
            self.lines.append((self.memo[key], op, left, right))
        return self.memo[key]


def _split(value: object) -> tuple[str, bool]:
    """``(reference to |value|, value is negative)``."""
    if isinstance(value, Symbol):
        return value.name, value.negative
    number = float(value)  # type: ignore[arg-type]
    return repr(abs(number)), number < 0.0


class Symbol:
    """A traced value, ``±`` a tape entry; arithmetic on it appends to its tape."""

    __slots__ = ("tape", "name", "negative")

    def __init__(self, tape: _Tape, name: str, negative: bool = False) -> None:
        self.tape, self.name, self.negative = tape, name, negative

    def __neg__(self) -> Symbol:
        return Symbol(self.tape, self.name, not self.negative)

    def __add__(self, other: object) -> Symbol:
        (a, na), (b, nb) = _split(self), _split(other)
        if na == nb:
            return Symbol(self.tape, self.tape.emit("+", a, b), na)
        return Symbol(self.tape, self.tape.emit("-", b, a) if na else self.tape.emit("-", a, b))

    __radd__ = __add__

    def __sub__(self, other: object) -> Symbol:
        return self + (-other)  # type: ignore[operator]

    def __rsub__(self, other: object) -> Symbol:
        return (-self) + other

    def __mul__(self, other: object) -> Symbol | float:
        (a, na), (b, nb) = _split(self), _split(other)
        if b == "0.0":
            return 0.0
        if b == "1.0":
            return Symbol(self.tape, a, na != nb)
        return Symbol(self.tape, self.tape.emit("*", a, b), na != nb)

    __rmul__ = __mul__


class Kernel:
    """A traced computation: :meth:`scalar` on floats, :meth:`batch` on arrays in chunks."""

    def __init__(self, tape: _Tape, n_inputs: int, outputs: list[object]) -> None:
        self.n_inputs = n_inputs
        self.outputs = [_split(o) for o in outputs]
        self.source = _scalar_source(tape, n_inputs, self.outputs)
        self.scalar = _compile(self.source)
        array_source, self.n_registers = _array_source(tape, n_inputs, self.outputs)
        self.array_source = array_source
        self._array = _compile(array_source)

    def batch(self, n: int, prepare, outputs: Sequence[NDArray[np.float64]]) -> None:  # noqa: ANN001
        """Evaluate on ``n`` poses into the ``(n,)`` (possibly strided) ``outputs``.

        ``prepare(start, stop, rows)`` returns the ``n_inputs`` input arrays of poses
        ``start:stop``; it may compute them into ``rows``, a ``(n_inputs, stop - start)`` work
        block, or return views of its own data.
        """
        size = min(n, CHUNK)
        work = np.empty((self.n_inputs + self.n_registers, size))
        for start in range(0, n, size):
            stop = min(start + size, n)
            block = work if stop - start == size else work[:, :stop - start]
            inputs = prepare(start, stop, block[:self.n_inputs])
            self._array(*inputs, *block[self.n_inputs:], *(o[start:stop] for o in outputs))


def _compile(source: str):  # noqa: ANN202
    namespace: dict[str, object] = {name: getattr(np, name) for name in
                                    (*_OPS.values(), "negative", "copyto")}
    exec(compile(source, "<mbotlib kernel>", "exec"), namespace)  # noqa: S102 - generated here
    return namespace["kernel"]


def _scalar_source(tape: _Tape, n_inputs: int, outputs: list[tuple[str, bool]]) -> str:
    body = [f"    {name} = {left} {op} {right}" for name, op, left, right in tape.lines]
    result = ", ".join(("-" if negative else "") + ref for ref, negative in outputs)
    return (f"def kernel({', '.join(f'x{i}' for i in range(n_inputs))}):\n" + "\n".join(body)
            + f"\n    return ({result},)\n")


def _array_source(tape: _Tape, n_inputs: int, outputs: list[tuple[str, bool]]
                  ) -> tuple[str, int]:
    """The chunk kernel: every tape entry written into a work row (``r*``), reused after the
    entry's last use, or straight into its output (``o*``) when it is one."""
    last_use = {ref: index for index, (_, _, *refs) in enumerate(tape.lines) for ref in refs}
    kept = {ref for ref, _ in outputs}
    direct = {}
    for k, (ref, negative) in enumerate(outputs):
        if ref.startswith("t") and not negative and ref not in direct:
            direct[ref] = f"o{k}"
    where: dict[str, str] = {f"x{i}": f"x{i}" for i in range(n_inputs)}
    free: list[str] = []
    n_registers = 0
    body = []
    for index, (name, op, left, right) in enumerate(tape.lines):
        operands = [where.get(ref, ref) for ref in (left, right)]
        for ref in {left, right}:
            if ref.startswith("t") and ref not in kept and last_use[ref] == index:
                free.append(where[ref])
        if name in direct:
            where[name] = direct[name]
        elif free:
            where[name] = free.pop()
        else:
            where[name], n_registers = f"r{n_registers}", n_registers + 1
        body.append(f"    {_OPS[op]}({operands[0]}, {operands[1]}, {where[name]})")
    for k, (ref, negative) in enumerate(outputs):
        if direct.get(ref) == f"o{k}":
            continue
        if not ref.startswith(("t", "x")):
            body.append(f"    o{k}.fill({'-' if negative else ''}{ref})")
        elif negative:
            body.append(f"    negative({where[ref]}, o{k})")
        else:
            body.append(f"    copyto(o{k}, {where[ref]})")
    registers = [f"r{i}" for i in range(n_registers)]
    args = [f"x{i}" for i in range(n_inputs)] + registers + [f"o{k}" for k in range(len(outputs))]
    return f"def kernel({', '.join(args)}):\n" + "\n".join(body or ["    pass"]) + "\n", n_registers


def trace(function, n_inputs: int) -> Kernel:  # noqa: ANN001
    """Record ``function(*inputs) -> sequence of components`` as a :class:`Kernel`."""
    tape = _Tape()
    outputs = list(function(*(Symbol(tape, f"x{i}") for i in range(n_inputs))))
    return Kernel(tape, n_inputs, outputs)


def cos_sin_rows(angles: NDArray[np.float64], rows: NDArray[np.float64]) -> None:
    """``cos`` of ``angles`` ``(k, m)`` into ``rows[:k]``, ``sin`` into ``rows[k:]``, through
    the tangent half-angle ``t = tan(θ/2)``, ``u = 1 + t²``: ``cos θ = 2/u − 1``,
    ``sin θ = 2t/u``.  One vectorized ``tan`` instead of numpy's scalar-path ``cos`` and
    ``sin`` (about twice as fast; errors of a few ulp)."""
    k = angles.shape[0]
    cos, sin = rows[:k], rows[k:]
    np.multiply(angles, 0.5, sin)
    np.tan(sin, sin)
    np.multiply(sin, sin, cos)
    np.add(cos, 1.0, cos)
    np.divide(sin, cos, sin)
    np.add(sin, sin, sin)
    np.divide(2.0, cos, cos)
    np.subtract(cos, 1.0, cos)


def shifted_cos_sin(ct: Sequence[Component], st: Sequence[Component],
                    offsets: NDArray[np.float64]) -> tuple[list[Component], list[Component]]:
    """``cos`` and ``sin`` of ``q_i + offset_i`` from those of ``q_i``: the angle-sum identities
    with the constants folded, so an offset of a multiple of pi/2 costs nothing."""
    co = [exact(math.cos(o)) for o in offsets]
    so = [exact(math.sin(o)) for o in offsets]
    return ([sub(mul(co[i], ct[i]), mul(so[i], st[i])) for i in range(len(offsets))],
            [add(mul(co[i], st[i]), mul(so[i], ct[i])) for i in range(len(offsets))])
