"""The 3-D model: geometry consistent with the kinematics, animation, offline HTML, fallback."""

import base64
import dataclasses
import io
import os
import re
from pathlib import Path

import meshcat
import numpy as np
import pytest
import umsgpack

from mbotlib import kinematics
from mbotlib.presentation import static_scene, viz

BOOK_EXT = Path(__file__).resolve().parent.parent / "book" / "_ext"

MODEL = kinematics.mbot()
Q_MID = (MODEL.lower + MODEL.upper) / 2


def _trajectory(duration=2.0, samples=201):
    t = np.linspace(0.0, duration, samples)
    q = np.outer(np.sin(np.pi * t / (2 * duration)) ** 2, [1.2, 0.6, 0.5, 1.0, 1.2, 1.0])
    return t, q


def _world_part(part, q, model=MODEL):
    """The part's pose in {B}."""
    return viz.frame_poses(q, model)[part.frame] @ part.pose


def _parts(model=MODEL):
    return {part.name: part for part in viz.arm_parts(model)}


def _decoded(scene):
    return [umsgpack.unpackb(c) for c in scene.commands]


def test_link_frames_are_the_partial_products_of_eq_3(rng):
    q = rng.uniform(-np.pi, np.pi, (20, 6))
    frames = kinematics.link_frames(q)
    assert frames.shape == (20, 7, 4, 4)
    np.testing.assert_allclose(frames[:, 0], np.broadcast_to(np.eye(4), (20, 4, 4)))
    np.testing.assert_allclose(frames[:, 6], kinematics.fkine(q), atol=1e-14)
    step = np.linalg.inv(frames[:, 3]) @ frames[:, 4]
    np.testing.assert_allclose(step, kinematics.link_transform(
        MODEL.alpha[3], MODEL.a[3], MODEL.d[3], q[:, 3] + MODEL.offset[3]), atol=1e-14)
    assert kinematics.link_frames(q[0]).shape == (7, 4, 4)
    with pytest.raises(ValueError, match="shape"):
        kinematics.link_frames(np.zeros(5))


def test_tool_frame_is_fk_with_the_tool(rng):
    q = rng.uniform(-np.pi, np.pi, (10, 6))
    poses = viz.frame_poses(q)
    assert poses.shape == (10, 8, 4, 4)
    np.testing.assert_allclose(poses[:, viz.TOOL], kinematics.fkine(q, tool=True), atol=1e-14)


@pytest.mark.parametrize("q", [np.zeros(6), Q_MID, np.array([0.3, -0.7, 1.9, 2.4, -1.1, 0.5])])
def test_drill_tip_is_the_fk_tool_point_and_drill_lies_on_the_tool_axis(q):
    tool = kinematics.fkine(q, tool=True)
    parts = _parts()
    burr = _world_part(parts["burr"], q)
    tip = burr[:3, 3] + parts["burr"].size[0] * tool[:3, 2]
    np.testing.assert_allclose(tip, tool[:3, 3], atol=1e-12)
    for name in ("drill", "burr_shank"):
        pose = _world_part(parts[name], q)
        np.testing.assert_allclose(pose[:3, 1], tool[:3, 2], atol=1e-12)  # cylinder axis = z_T
        along = (pose[:3, 3] - tool[:3, 3]) @ tool[:3, 2]
        assert along + parts[name].size[1] / 2 <= 1e-12      # the body is behind the tip
        np.testing.assert_allclose(np.cross(pose[:3, 3] - tool[:3, 3], tool[:3, 2]), 0, atol=1e-12)


@pytest.mark.parametrize("a3, d5", [(0.05, 0.06), (0.08, 0.045)])
def test_links_span_the_kinematic_lengths(a3, d5):
    model = dataclasses.replace(MODEL, a=np.array([0, 0, 0, a3, 0, 0.0]),
                                d=np.array([0, 0, 0, 0, d5, 0.0]))
    parts = _parts(model)
    frames = viz.frame_poses(Q_MID, model)
    link3 = _world_part(parts["link3"], Q_MID, model)
    assert parts["link3"].size[0] == pytest.approx(a3)
    np.testing.assert_allclose(link3[:3, 3] - link3[:3, 0] * a3 / 2, frames[3, :3, 3], atol=1e-12)
    np.testing.assert_allclose(link3[:3, 3] + link3[:3, 0] * a3 / 2, frames[4, :3, 3], atol=1e-12)
    # Link 4 runs from the elbow towards the wrist centre along z_5 and stops in the joint-5 drive.
    link4 = _world_part(parts["link4"], Q_MID, model)
    joint5 = _world_part(parts["joint5"], Q_MID, model)
    start = link4[:3, 3] + link4[:3, 1] * parts["link4"].size[1] / 2
    np.testing.assert_allclose(start, frames[4, :3, 3], atol=1e-12)
    np.testing.assert_allclose(link4[:3, 1], -frames[5, :3, 2], atol=1e-12)
    to_wrist = frames[5, :3, 3] - joint5[:3, 3]
    np.testing.assert_allclose(np.cross(to_wrist, frames[5, :3, 2]), 0, atol=1e-12)
    assert 0 < to_wrist @ frames[5, :3, 2] < d5


def test_scene_commands_place_every_part_and_triad():
    scene = viz.arm_scene(Q_MID)
    commands = _decoded(scene)
    objects = {c["path"] for c in commands if c["type"] == "set_object"}
    for part in viz.arm_parts():
        assert f"/meshcat/mbot/{viz.FRAME_NAMES[part.frame]}/{part.name}" in objects
    for frame in viz.TRIADS:
        assert f"/meshcat/mbot/{viz.FRAME_NAMES[frame]}/triad" in objects
    transforms = {c["path"]: np.array(c["matrix"]).reshape(4, 4).T
                  for c in commands if c["type"] == "set_transform"}
    poses = viz.frame_poses(Q_MID)
    for i in range(1, 7):
        np.testing.assert_allclose(transforms[f"/meshcat/mbot/link{i}"], poses[i], atol=1e-6)
    np.testing.assert_allclose(transforms["/meshcat/mbot"], viz.hanging_mount(), atol=1e-6)
    assert viz.hanging_mount()[2, 2] == pytest.approx(-1.0)  # z_B points down: "inverted +z"


def test_animation_frames_follow_the_trajectory():
    t, q = _trajectory(duration=2.0)
    scene = viz.StaticScene()
    viz.build_scene(scene)
    n = viz.animate(scene, t, q, fps=25)
    assert n == 51
    times, samples = viz.resample(t, q, 25)
    (command,) = [c for c in _decoded(scene) if c["type"] == "set_animation"]
    clips = {a["path"]: a["clip"] for a in command["animations"]}
    poses = viz.frame_poses(samples)
    for i in range(4, 7):      # the elbow and wrist frames move and rotate
        clip = clips[f"/meshcat/mbot/link{i}"]
        assert clip["fps"] * (times[-1] - times[0]) == pytest.approx(n - 1)
        tracks = {track["name"]: track["keys"] for track in clip["tracks"]}
        assert [k["time"] for k in tracks[".position"]] == list(range(n))
        positions = np.array([k["value"] for k in tracks[".position"]])
        np.testing.assert_allclose(positions, poses[:, i, :3, 3], atol=1e-6)
        xyzw = np.array([k["value"] for k in tracks[".quaternion"]])
        assert len(xyzw) == n
    # The shoulder frames only rotate: their constant position tracks are left out.
    assert [tr["name"] for tr in clips["/meshcat/mbot/link1"]["tracks"]] == [".quaternion"]
    assert command["options"]["repetitions"] == float("inf")
    path = [c for c in _decoded(scene) if c["path"] == "/meshcat/mbot/link0/path"]
    assert len(path) == 1


def test_resample_keeps_the_end_points_and_interpolates_linearly():
    t = np.array([0.0, 1.0, 3.0])
    q = np.outer([0.0, 1.0, 0.0], np.ones(6))
    times, samples = viz.resample(t, q, fps=2)
    np.testing.assert_allclose(times, np.linspace(0, 3, 7))
    np.testing.assert_allclose(samples[:, 0], [0, 0.5, 1, 0.75, 0.5, 0.25, 0], atol=1e-12)
    with pytest.raises(ValueError, match="strictly increasing"):
        viz.resample([0.0, 1.0, 1.0], np.zeros((3, 6)), 30)
    with pytest.raises(ValueError, match=r"\(N, 6\)"):
        viz.resample([0.0, 1.0], np.zeros((2, 5)), 30)
    with pytest.raises(ValueError, match="at least two"):
        viz.resample([0.0], np.zeros((1, 6)), 30)
    with pytest.raises(ValueError, match="fps"):
        viz.resample([0.0, 1.0], np.zeros((2, 6)), 0)


def test_bad_poses_and_mounts_raise():
    with pytest.raises(ValueError, match=r"shape \(6,\)"):
        viz.arm_scene(np.zeros((2, 6)))
    with pytest.raises(ValueError, match="finite"):
        viz.arm_scene(np.full(6, np.nan))
    with pytest.raises(ValueError, match="rigid"):
        viz.arm_scene(np.zeros(6), mount=np.diag([2.0, 1, 1, 1]))


def _script_sources(page):
    """The ``src`` of every ``<script>`` tag, and the expressions the book loader assigns."""
    return (re.findall(r"<script[^>]*\bsrc\s*=\s*['\"]?([^'\" >]+)", page)
            + re.findall(r"script\.src = ([^;]*);", page))


@pytest.mark.parametrize("viewer", ["inline", "book"])
def test_static_html_fetches_nothing_from_the_network(viewer):
    t, q = _trajectory()
    page = viz.arm_scene(q, t).html(viewer)
    assert not re.search(r"<script[^>]*\bsrc\s*=\s*['\"]?(https?:)?//", page, re.I)
    assert not any(re.search(r"https?:|//", src) for src in _script_sources(page))
    assert not re.search(r"unpkg|jsdelivr|cdnjs|googleapis", page)
    if viewer == "inline":
        assert static_scene.VIEWER_JS.read_text(encoding="utf-8") in page
    else:
        assert _script_sources(page) == [
            f"(root === undefined ? '' : root) + '{static_scene.BOOK_VIEWER_JS}'"]
        assert "data-content_root" not in page and "dataset.content_root" in page


def test_static_html_is_small_and_deterministic():
    t, q = _trajectory(duration=4.0)
    first = viz.arm_scene(q, t).html("book")
    assert first == viz.arm_scene(q, t).html("book")
    assert len(first) < 120_000                                  # 121 frames, 6 links
    assert len(viz.arm_scene(Q_MID).html("book")) < 30_000
    assert len(viz.arm_scene(Q_MID).html("inline")) < len(first) + 1_000_000
    with pytest.raises(ValueError, match="viewer"):
        viz.arm_scene(Q_MID).html("cdn")


def test_show_in_book_references_the_served_viewer_only_in_a_book_build(monkeypatch):
    monkeypatch.delenv(static_scene.BOOK_ENV, raising=False)
    live = viz.show_in_book(Q_MID).data
    monkeypatch.setenv(static_scene.BOOK_ENV, static_scene.BOOK_VIEWER_JS)
    book = viz.show_in_book(Q_MID).data
    assert len(live) > 800_000 > 30_000 > len(book)
    for output in (live, book):
        assert output.startswith('<div class="mbot-meshcat-scene"><iframe class="mbot-meshcat"')
        srcdoc = re.search(r'srcdoc="([^"]*)"', output).group(1)   # escaped: no raw quote inside
        assert srcdoc.startswith("<!DOCTYPE html>") and srcdoc.rstrip().endswith("</html>")
        assert output.endswith("</iframe></div>")


def test_sphinx_extension_serves_the_viewer(tmp_path, monkeypatch):
    from sphinx.application import Sphinx

    monkeypatch.delenv(static_scene.BOOK_ENV, raising=False)
    src = tmp_path / "src"
    src.mkdir()
    (src / "conf.py").write_text(f"import sys\nsys.path.insert(0, {str(BOOK_EXT)!r})\n"
                                 "extensions = ['meshcat_viewer']\n")
    (src / "index.rst").write_text("Test\n====\n")
    app = Sphinx(str(src), str(src), str(tmp_path / "html"), str(tmp_path / "doctrees"), "html",
                 status=None, warning=io.StringIO(), freshenv=True)
    app.build()
    assert os.environ[static_scene.BOOK_ENV] == static_scene.BOOK_VIEWER_JS
    served = tmp_path / "html" / static_scene.BOOK_VIEWER_JS
    assert served.read_bytes() == static_scene.VIEWER_JS.read_bytes()
    assert served.with_name("main.min.js.LICENSE.txt").is_file()


def test_live_visualizer_receives_the_same_scene():
    t, q = _trajectory()
    vis = meshcat.Visualizer()
    try:
        viz.build_scene(vis)
        viz.animate(vis, t, q)
        served = vis.static_html()
    finally:
        vis.window.server_proc.kill()
        vis.window.server_proc.wait()
    blobs = re.findall(r"octet-binary;base64,([A-Za-z0-9+/=]+)", served)
    live = {(c["type"], c["path"]) for c in map(umsgpack.unpackb, map(base64.b64decode, blobs))}
    recorded = {(c["type"], c["path"]) for c in _decoded(viz.arm_scene(q, t))}
    assert live == recorded


def test_fallback_figure_builds_headless():
    import matplotlib

    matplotlib.use("Agg")
    _, q = _trajectory()
    ax = viz.plot_arm(Q_MID, trajectory=q)
    assert ax.name == "3d" and ax.get_aspect() == "equal"
    assert all("[mm]" in label for label in (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()))
    assert ax.get_title() == ""            # the caption carries the figure's title
    assert len(ax.collections) == len(viz.arm_parts())
    buffer = io.BytesIO()
    ax.figure.savefig(buffer, format="png")
    assert buffer.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"
    matplotlib.pyplot.close(ax.figure)
    with pytest.raises(ValueError, match="shape"):
        viz.plot_arm(np.zeros(5))


def test_each_joint_drive_is_on_its_joint_axis():
    parts = _parts()
    frames = viz.frame_poses(Q_MID)
    for i in range(1, 7):
        drive = _world_part(parts[f"joint{i}"], Q_MID)
        np.testing.assert_allclose(np.abs(drive[:3, 1] @ frames[i, :3, 2]), 1.0, atol=1e-12)
        offset = drive[:3, 3] - frames[i, :3, 3]
        np.testing.assert_allclose(np.cross(offset, frames[i, :3, 2]), 0, atol=1e-12)
