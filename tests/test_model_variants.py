"""The model variants the ledger's investigations use: inertia checks, centre-of-mass frame
conventions, reflected rotors, resolved rates through the joint servos, and the Chapter 4
block diagrams drawn from the model objects."""

from dataclasses import replace

import control as ct
import matplotlib.pyplot as plt
import numpy as np
import pytest

from mbotlib import control, data, drive, dynamics, kinematics, resolved_rate
from mbotlib.presentation import diagrams


def test_physically_consistent():
    good = np.diag([1.0, 1.0, 1.5])
    assert dynamics.physically_consistent(good)
    assert not dynamics.physically_consistent(np.diag([1.0, 1.0, 2.5]))     # triangle
    assert not dynamics.physically_consistent(np.diag([1.0, -1.0, 1.0]))    # not definite
    both = dynamics.physically_consistent(np.stack([good, np.diag([1.0, 1.0, 3.0])]))
    assert both.tolist() == [True, False]
    with pytest.raises(ValueError, match="shape"):
        dynamics.physically_consistent(np.eye(2))
    with pytest.raises(ValueError, match="symmetric"):
        dynamics.physically_consistent(np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]]))
    assert dynamics.physically_consistent(dynamics.mbot_inertia().inertia).all()


@pytest.mark.parametrize("convention", ["previous", "next", "standard-dh"])
def test_com_frame_conventions(convention):
    kin, links = kinematics.mbot(), dynamics.mbot_inertia()
    moved = dynamics.with_com_frame(convention, (4,), links, kin)
    frames = list(kinematics.link_frames(np.zeros(6), kin))
    frames.append(frames[-1] @ kin.tool)
    table = {"previous": frames[4], "next": frames[6],
             "standard-dh": frames[5] @ dynamics._std_dh_offset(kin, 5)}[convention]
    world_moved = frames[5] @ np.append(moved.com[4], 1.0)
    world_table = table @ np.append(links.com[4], 1.0)
    assert np.allclose(world_moved, world_table)
    assert np.allclose(moved.com[[0, 1, 2, 3, 5]], links.com[[0, 1, 2, 3, 5]])
    assert np.allclose(np.linalg.eigvalsh(moved.inertia[4]), np.linalg.eigvalsh(links.inertia[4]))


def test_com_frame_errors_and_identity():
    assert dynamics.with_com_frame("mdh") is dynamics.mbot_inertia()
    with pytest.raises(ValueError, match="convention"):
        dynamics.with_com_frame("cad")
    with pytest.raises(ValueError, match="link index"):
        dynamics.with_com_frame("next", (6,))


def test_reflected_rotor():
    assert dynamics.reflected_rotor_inertia(25e-9, 214.28) == pytest.approx(1.1479e-3, rel=1e-4)


def test_resolved_rate_through_servos():
    center = data.scalar("circle_center").si
    t = np.arange(0.0, 1.0, 0.01)
    path = resolved_rate.helix(center, 0.01, 0.01, 0.6, t)
    first = kinematics.fkine(data.scalar("ready_pose").si)
    first[:3, 3] = path.position[0]
    q0 = kinematics.nearest_solution(kinematics.ikine(first), data.scalar("ready_pose").si,
                                     limits=False)
    run = resolved_rate.resolved_rate(q0, path)
    servoed = resolved_rate.through_servos(run, path, drive.thesis_drive(),
                                           control.thesis_cascade(800e-6, 3.2e-3), step=800e-6)
    assert servoed.q.shape == run.q.shape
    lag = np.abs(servoed.q - run.q).max()
    assert 0 < lag < 1e-3            # the servos follow, but not perfectly
    assert np.allclose(servoed.position, kinematics.fkine(servoed.q)[:, :3, 3])


def test_tf_text():
    s = ct.tf("s")
    assert diagrams.tf_text(110 * (s + 60) / (s + 6), factored=True) == "110 (s + 60) / (s + 6)"
    assert diagrams.tf_text(ct.tf([9.204e6], [1, 7.266e5, 4.768e6])) == \
        "9.204e6 / (s² + 7.266e5 s + 4.768e6)"
    assert diagrams.tf_text(ct.tf([112.26], [1]), digits=5) == "112.26"


def _texts(ax):
    return " ".join(t.get_text() for t in ax.texts)


def test_drive_diagram_is_drawn_from_the_drive():
    plant = drive.thesis_drive()
    fig, ax = plt.subplots()
    text = _texts(diagrams.drive_model(plant, ax=ax))
    assert f"R_a = {plant.params.R_a:.3g} Ω" in text and f"K_r = {plant.params.K_r:g}" in text
    other = replace(plant, params=replace(plant.params, R_a=12.5))
    fig2, ax2 = plt.subplots()
    assert "R_a = 12.5 Ω" in _texts(diagrams.drive_model(other, ax=ax2))
    plt.close(fig)
    plt.close(fig2)


def test_loop_diagrams_show_their_transfer_functions():
    c1, c2 = control.thesis_cascade()
    g = drive.thesis_drive().velocity_tf()
    fig, (a, b, c, d) = plt.subplots(4)
    assert "110 (s + 60) / (s + 6)" in _texts(diagrams.velocity_loop(c1, g, a))
    assert "112.26" in _texts(diagrams.position_loop(c2, ct.feedback(c1 * g), b))
    assert "Σ" in _texts(diagrams.dynamic_compensation(c))
    assert "position sensor" in _texts(diagrams.control_outline(d))
    plt.close(fig)


def test_models_are_immutable_so_the_compiled_kernels_cannot_go_stale():
    """The compiled kernels are cached per model object: a model's arrays are read-only, so an
    in-place edit raises instead of leaving fkine/rnea on the old parameters; a variant is a
    ``dataclasses.replace`` with new arrays, and its kernels see the change."""
    kin, links = kinematics.mbot(), dynamics.mbot_inertia()
    q = np.full(6, 0.3)
    before = kinematics.fkine(q, kin)
    with pytest.raises(ValueError, match="read-only"):
        kin.a[3] += 0.05
    with pytest.raises(ValueError, match="read-only"):
        links.mass[5] = 1.0
    longer = replace(kin, a=kin.a + np.eye(6)[3] * 0.05)
    assert not np.allclose(kinematics.fkine(q, longer), before)
    assert np.allclose(kinematics.fkine(q, kin), before)
    source = np.array(kin.d)
    copied = replace(kin, d=source)
    source[4] += 1.0
    assert np.allclose(kinematics.fkine(q, copied), before)
    heavier = replace(links, mass=links.mass * 2)
    assert not np.allclose(dynamics.gravity_torque(q, kin, heavier),
                           dynamics.gravity_torque(q, kin, links))
