"""The Chapter 4 SymPy helpers: the drive's speed per volt and the first-order recursion."""

import sympy as sp

from mbotlib import symbolic


def test_speed_per_volt_of_the_motor_equations_is_eq_76():
    r_a, l_a, k_m, j, b = sp.symbols("R_a L_a k_m J B")
    expected = k_m / ((r_a + symbolic.S * l_a) * (symbolic.S * j + b) + k_m**2)
    assert sp.simplify(symbolic.speed_per_volt(symbolic.motor_equations()) - expected) == 0


def test_first_order_recursion_of_a_lag():
    k, z0, p0 = sp.symbols("K z_0 p_0")
    form = symbolic.first_order_recursion(k * (symbolic.Z - z0) / (symbolic.Z - p0))
    expected = k * (symbolic.E_K - z0 * symbolic.E_KM1) + p0 * symbolic.U_KM1
    assert sp.simplify(form - expected) == 0
