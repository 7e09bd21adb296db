"""The controller redesign of Chapter 8: its coefficients in the firmware are generated from the
design, and the design meets §4.1.1 in the linear model over every joint's inertia range."""

import math

import control as ct
import pytest

from mbotlib import control, redesign
from mbotlib.controller import firmware


def test_firmware_gains_are_generated_from_the_design():
    """controller_gains.h is exactly what the generator writes from the designs: a design change
    (or a hand edit of the header) fails here until `python -m mbotlib.controller.firmware`
    is run."""
    assert firmware.GAINS_HEADER.read_text() == redesign.firmware_header()
    header = redesign.read_firmware_header(firmware.GAINS_HEADER)
    assert header["thesis"] == redesign.fixed_point(redesign.thesis_design())
    assert header["redesign"] == redesign.fixed_point(redesign.design())


def test_generator_detects_a_changed_design():
    other = redesign.design(position_gain=90.0)
    assert redesign.firmware_header((other, redesign.thesis_design())) != \
        firmware.GAINS_HEADER.read_text()


def test_thesis_integers_are_the_printed_coefficients():
    """The thesis's build keeps the integers it always had (Eq. (101)-(102) as printed)."""
    fixed = redesign.fixed_point(redesign.thesis_design())
    assert (fixed.inner_gain_fixed, fixed.delta_shift, fixed.zero_complement_q16,
            fixed.pole_complement_q23, fixed.outer_gain_q16, fixed.low_pass_shift,
            fixed.average_shift) == \
        (675, 0, 3139, 40265, 47085, 1, 2)


def test_fixed_point_realizes_the_design():
    d = redesign.design()
    gain, zero, pole, position_gain = redesign.fixed_point(d).realized()
    assert gain == pytest.approx(d.gain, rel=1e-3)  # Q7: 1 part in 785
    assert zero == pytest.approx(d.zero, abs=1 / 65536)
    assert pole == d.pole == 1.0
    assert position_gain == pytest.approx(d.position_gain, rel=1e-4)


def test_fixed_point_rejects_what_the_firmware_cannot_run():
    bad = redesign.Design("x", 8.0, 0.98, 1.0, 500.0, control.VelocityFilter(1.0, 4))
    with pytest.raises(ValueError, match="formats"):
        redesign.fixed_point(bad)
    with pytest.raises(ValueError, match="powers of two"):
        redesign.fixed_point(redesign.Design("x", 8.0, 0.98, 1.0, 90.0,
                                             control.VelocityFilter(0.3, 4)))


def test_sampled_drive_is_the_zoh_drive_without_delay():
    drive = redesign.drive_for(2.44e-4)
    exact = redesign.sampled_drive(drive, 800e-6, 0.0)
    reference = ct.c2d(ct.ss(drive.without_inductance().velocity_tf()), 800e-6, "zoh")
    ours = ct.step_response(exact[1, 0], T=50).outputs.squeeze()
    theirs = ct.step_response(reference, T=50).outputs.squeeze()
    assert ours == pytest.approx(theirs, rel=1e-9, abs=1e-12)
    with pytest.raises(ValueError):
        redesign.sampled_drive(drive, 800e-6, 800e-6)


@pytest.mark.parametrize("joint", range(1, 7))
def test_linear_design_meets_the_requirements_over_the_inertia_range(joint):
    """§4.1.1 (Eq. (53)-(63)) in the sampled linear model with the 200 µs delay and the
    estimate: velocity loop rise <= 4.8 ms, overshoot <= 20 %, settling <= 24 ms; position
    loop rise <= 19.2 ms, settling <= 96 ms, no overshoot (zeta = 1); margins >= 6 dB, 45 deg."""
    d = redesign.design()
    for inertia in redesign.joint_inertia_range(joint):
        drive = redesign.drive_for(inertia)
        inner = control.step_metrics(redesign.velocity_closed_loop(d, drive)[1, 0], 0.3,
                                     yfinal=1.0)
        outer = control.step_metrics(redesign.position_closed_loop(d, drive), 0.5, yfinal=1.0)
        assert inner.rise_time <= 4.8e-3 and inner.overshoot <= 20 and inner.settling_time <= 24e-3
        assert outer.rise_time <= 19.2e-3 and outer.settling_time <= 96e-3
        assert outer.overshoot < 1.0
        for loop in (redesign.velocity_open_loop(d, drive), redesign.position_open_loop(d, drive)):
            m = redesign.margins(loop)
            assert m.gain_db >= 6 and m.phase_deg >= 45 and math.isfinite(m.delay_ms)
