"""The cascaded-loop simulator against python-control, and its sensor and actuator."""

from fractions import Fraction

import control as ct
import numpy as np
import pytest

from mbotlib import control, drive, simulation
from mbotlib.control import VelocityFilter
from mbotlib.simulation import Actuator, Sensor

TI, TO = 800e-6, 3.2e-3


@pytest.fixture(scope="module")
def plant():
    return drive.thesis_drive()


def test_integration_step_divides_both_periods():
    assert simulation.integration_step(control.thesis_cascade(TI, TO)) == Fraction(1, 20_000)
    assert simulation.integration_step(control.thesis_cascade()) == Fraction(1, 100_000)
    assert simulation.integration_step(control.thesis_cascade(), 20e-6) == Fraction(1, 50_000)
    with pytest.raises(ValueError, match="step must be > 0"):
        simulation.integration_step(control.thesis_cascade(), 0.0)


def _closed_loop(plant, cascade):
    """The cascade closed by python-control (single rate or continuous)."""
    p = plant.state_space()[:2, 0]
    dt = cascade.velocity.dt
    if dt:
        p = ct.c2d(p, dt, "zoh")
    p = ct.ss(p, inputs="v", outputs=["theta", "omega"], name="P")
    vel = ct.ss(cascade.velocity, inputs="ew", outputs="v", name="C1")
    pos = ct.ss(cascade.position, inputs="et", outputs="wc", name="C2")
    s1 = ct.summing_junction(["wc", "-omega"], "ew", dt=dt)
    s2 = ct.summing_junction(["r", "-theta"], "et", dt=dt)
    return ct.interconnect([p, vel, pos, s1, s2], inputs="r", outputs="theta")


def test_cascade_discrete_single_rate_is_exact(plant):
    cascade = control.thesis_cascade(TI, TI)
    t = np.array([0.0, 0.1])
    r = simulation.simulate_cascade(plant, cascade, t, np.ones(2), theta0=0.0)
    k = np.arange(0, 0.1, TI)
    exact = ct.forced_response(_closed_loop(plant, cascade), T=k, U=np.ones_like(k)).outputs
    np.testing.assert_allclose(r.theta[::16][: k.size], exact, atol=1e-9)


def test_cascade_continuous_matches_python_control(plant):
    cascade = control.thesis_cascade()
    t = np.array([0.0, 0.1])
    r = simulation.simulate_cascade(plant, cascade, t, np.ones(2), theta0=0.0)
    exact = ct.step_response(_closed_loop(plant, cascade), T=r.time).outputs
    np.testing.assert_allclose(r.theta, exact, atol=1e-3)


def test_cascade_multirate_saturation_and_friction(plant):
    t = np.array([0.0, 2.0])
    cascade = control.thesis_cascade(TI, TO)
    r = simulation.simulate_cascade(plant, cascade, t, 0.1 * np.ones(2), theta0=0.0,
                                    actuator=Actuator(5.0), friction=True)  # anti-windup: default
    assert r.time[1] == pytest.approx(50e-6)
    ticks = r.omega_command[: r.time.size // 64 * 64].reshape(-1, 64)
    assert np.all(ticks == ticks[:, :1])  # the position loop updates every 3.2 ms only
    assert np.max(np.abs(r.voltage)) == pytest.approx(5.0)
    assert np.max(np.abs(r.command)) > 5.0  # the command saturates
    assert abs(r.position_error[-1]) < 1e-4
    wound = simulation.simulate_cascade(plant, cascade, t, 0.1 * np.ones(2), theta0=0.0,
                                        actuator=Actuator(5.0, anti_windup=False), friction=True)
    assert np.max(np.abs(wound.position_error[-4000:])) > 0.1  # Eq. (101) as printed winds up


def test_cascade_sensor_options_and_delay(plant):
    t = np.linspace(0, 0.2, 201)
    ref = 0.2 * np.minimum(t / 0.1, 1.0)
    cascade = control.thesis_cascade(TI, TO)
    base = simulation.simulate_cascade(plant, cascade, t, ref)
    sensed = simulation.simulate_cascade(plant, cascade, t, ref,
                                         sensor=Sensor(2 * np.pi / 2**14, VelocityFilter()))
    assert abs(sensed.theta[-1] - base.theta[-1]) < 2e-3
    delayed = simulation.simulate_cascade(plant, cascade, t, ref, actuator=Actuator(delay=200e-6))
    first = np.argmax(base.voltage != 0)
    assert np.argmax(delayed.voltage != 0) == first + 4


def test_cascade_rejects_bad_input(plant):
    cascade = control.thesis_cascade(TI, TO)
    t = np.array([0.0, 0.1])
    with pytest.raises(ValueError, match="not a multiple"):
        simulation.simulate_cascade(plant, cascade, t, np.ones(2), step=30e-6)
    with pytest.raises(ValueError, match="match t's shape"):
        simulation.simulate_cascade(plant, cascade, t, np.ones(3))
    with pytest.raises(ValueError, match="strictly increasing"):
        simulation.simulate_cascade(plant, cascade, np.array([0.0, 0.0]), np.ones(2))
    with pytest.raises(ValueError, match="voltage_limit"):
        Actuator(voltage_limit=-5)
    with pytest.raises(ValueError, match="resolution"):
        Sensor(resolution=0.0)
    with pytest.raises(ValueError, match="shorter than the velocity period"):
        simulation.simulate_cascade(plant, cascade, t, np.ones(2), actuator=Actuator(delay=TI))
    with pytest.raises(ValueError, match="discrete velocity controller"):
        simulation.simulate_cascade(plant, control.thesis_cascade(), t, np.ones(2),
                                    sensor=Sensor(velocity=VelocityFilter()))


def test_velocity_filter(plant):
    """§5.4's filtered difference: a ramp's speed after the low-pass and the moving average."""
    t = np.linspace(0, 0.2, 201)
    ref = 0.2 * np.minimum(t / 0.1, 1.0)
    cascade = control.thesis_cascade(TI, TO)
    plain = simulation.simulate_cascade(plant, cascade, t, ref,
                                        sensor=Sensor(velocity=VelocityFilter()))
    exact = simulation.simulate_cascade(plant, cascade, t, ref)
    assert np.abs(plain.theta - exact.theta).max() > 0  # the estimate is not the exact speed
    filtered = simulation.simulate_cascade(plant, cascade, t, ref,
                                           sensor=Sensor(velocity=VelocityFilter(0.5, 4)))
    assert np.abs(filtered.theta - plain.theta).max() > 1e-4  # the lag changes the loop
