"""Symbolic (SymPy) derivations checked against the printed equations: the kinematics of
Chapter 2, the drive model and the difference equations of Chapter 4.

The shorthand of §2.5.1, ``c_i = cos(theta_i)`` and ``s_i = sin(theta_i)``, is available as
:data:`SHORTHAND` so that printed formulas can be transcribed as written (``"c1*s2 - s1*s3"``).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

THETA = sp.symbols("theta1:7", real=True)
A3, D5 = sp.symbols("a3 d5", positive=True)
#: ``c1..c6``, ``s1..s6`` → ``cos(theta_i)``, ``sin(theta_i)``, plus the link symbols.
SHORTHAND: dict[str, sp.Expr] = {
    **{f"c{i + 1}": sp.cos(t) for i, t in enumerate(THETA)},
    **{f"s{i + 1}": sp.sin(t) for i, t in enumerate(THETA)},
    **{f"theta{i + 1}": t for i, t in enumerate(THETA)},
    "a3": A3,
    "d5": D5,
}


def parse(text: str, **symbols: sp.Expr) -> sp.Expr:
    """A printed formula in the thesis shorthand, as a SymPy expression (or Matrix)."""
    return sp.sympify(text, locals={**SHORTHAND, "Matrix": sp.Matrix, **symbols})


def to_shorthand(expr: sp.Expr) -> sp.Expr:
    """Rewrite ``cos(theta_i)``/``sin(theta_i)`` as the symbols ``c_i``/``s_i`` for display."""
    names = {v: sp.Symbol(k) for k, v in SHORTHAND.items() if k[0] in "cs"}
    return expr.xreplace(names)


def link_transform(alpha: sp.Expr, a: sp.Expr, d: sp.Expr, theta: sp.Expr) -> sp.Matrix:
    """The MDH link transform ``{}^{i-1}T_i`` of Eq. (2) (Craig [13])."""
    ct, st, ca, sa = sp.cos(theta), sp.sin(theta), sp.cos(alpha), sp.sin(alpha)
    return sp.Matrix([
        [ct, -st, 0, a],
        [st * ca, ct * ca, -sa, -sa * d],
        [st * sa, ct * sa, ca, ca * d],
        [0, 0, 0, 1],
    ])


MDHRow = tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]


def table_2_1(a: Sequence[sp.Expr] | None = None,
              d: Sequence[sp.Expr] | None = None) -> list[MDHRow]:
    """Rows ``(alpha_{i-1}, a_{i-1}, d_i, theta_i + offset_i)`` of Table 2.1, symbolic.

    By default the lengths are the reconstructed pattern (``a_3`` and ``d_5`` only); pass
    ``a``/``d`` (six entries each) to keep other cells as unknowns.
    """
    pi = sp.pi
    alpha = (0, -pi / 2, pi / 2, -pi / 2, pi / 2, -pi / 2)
    offset = (0, -pi / 2, 0, pi / 2, 0, 0)
    a = a if a is not None else (0, 0, 0, A3, 0, 0)
    d = d if d is not None else (0, 0, 0, 0, D5, 0)
    return [(alpha[i], a[i], d[i], THETA[i] + offset[i]) for i in range(6)]


def chain(rows: Sequence[MDHRow]) -> list[sp.Matrix]:
    """Cumulative products ``{}^0T_0 = I, {}^0T_1, ..., {}^0T_6`` of Eq. (3).

    SymPy folds the constant offsets (``cos(theta_2 - pi/2) = sin(theta_2)``) on its own and
    the twists are multiples of pi/2, so the products stay polynomial in ``c_i, s_i``; they are
    factored per element but not trigonometrically simplified (which is slow and not needed).
    """
    frames = [sp.eye(4)]
    for row in rows:
        frames.append((frames[-1] * link_transform(*row)).applyfunc(sp.factor_terms))
    return frames


def fkine(rows: Sequence[MDHRow] | None = None) -> sp.Matrix:
    """``{}^0T_6`` of Eq. (3)–(4)."""
    return chain(rows or table_2_1())[-1]


def jacobian_blocks(rows: Sequence[MDHRow] | None = None
                    ) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """The blocks of Eq. (27)–(30) with the velocity reference point at the base origin, the
    intersection of axes 1–3 (§2.7).

    Returns ``(Jw13, Jv13, Jv46)``: the angular part of joints 1–3 in {0}, the linear part of
    joints 1–3 in {0} (zero, Eq. (28)), and the linear part of joints 4–6 expressed in {3}.
    {3} shares the base origin, and a rotation does not change a determinant, so
    ``det J = ± det(Jw13) det(Jv46)`` (Eq. (30)) with the short {3}-frame expressions.
    """
    rows = list(rows or table_2_1())
    shoulder = chain(rows[:3])
    arm = chain(rows[3:])                       # frames {4}..{6} relative to {3}

    def columns(frames: list[sp.Matrix]) -> tuple[list[sp.Matrix], list[sp.Matrix]]:
        z = [f[:3, 2] for f in frames[1:]]
        p = [f[:3, 3] for f in frames[1:]]
        # linear velocity at the base origin: z_i × (0 - p_i)
        return z, [(-zi.cross(pi)).applyfunc(sp.factor_terms) for zi, pi in zip(z, p, strict=True)]

    z13, v13 = columns(shoulder)
    _, v46 = columns(arm)
    return sp.Matrix.hstack(*z13), sp.Matrix.hstack(*v13), sp.Matrix.hstack(*v46)


# --- Chapter 4: the DC drive and the digital controller ---------------------------------

#: The Laplace variable and the symbols of the drive model, Eq. (69)–(72).
S = sp.Symbol("s")
V_A, I_A, OMEGA_M, C_M, V_B = sp.symbols("V_a I_a Omega_m C_m V_b")
#: ``z``, the delayed error and output of a first-order recursion (Eq. (101)).
Z = sp.Symbol("z")
E_K, E_KM1, U_KM1 = sp.symbols("e_k e_km1 u_km1")


def motor_equations(load: sp.Expr | int = 0) -> list[sp.Eq]:
    """Eq. (69)–(72) in ``s``: armature circuit, rotor, torque constant and back-EMF; ``load``
    is a torque on the rotor (the reflected load of Eq. (80))."""
    r_a, l_a, k_m, j, b = sp.symbols("R_a L_a k_m J B")
    return [sp.Eq(V_A, r_a * I_A + S * l_a * I_A + V_B),
            sp.Eq(S * j * OMEGA_M, C_M - b * OMEGA_M - load),
            sp.Eq(C_M, k_m * I_A), sp.Eq(V_B, k_m * OMEGA_M)]


def speed_per_volt(equations: Sequence[sp.Eq]) -> sp.Expr:
    """``Ω_m / V_a`` of the drive equations (Eq. (76) for :func:`motor_equations`)."""
    solution = sp.solve(list(equations), [I_A, OMEGA_M, C_M, V_B], dict=True)[0]
    return sp.factor(solution[OMEGA_M] / V_A)


def first_order_recursion(d: sp.Expr) -> sp.Expr:
    """``u[k]`` of a first-order ``D(z)`` in ``Z``, from ``den(q) U = num(q) E`` with
    ``q = z⁻¹`` (the form of Eq. (101)–(102)), in ``E_K``, ``E_KM1``, ``U_KM1``."""
    q = sp.Symbol("q")
    num_q, den_q = sp.fraction(sp.together(d.subs(Z, 1 / q)))
    n = sp.Poly(sp.expand(num_q), q).all_coeffs()[::-1] + [0]
    den = sp.Poly(sp.expand(den_q), q).all_coeffs()[::-1] + [0]
    return sp.expand((n[0] * E_K + n[1] * E_KM1 - den[1] * U_KM1) / den[0])
