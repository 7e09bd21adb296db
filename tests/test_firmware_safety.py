"""The firmware's safety promises under hostile input, end to end on the real ELF in the
simulated ATmega328P (cycle-exact harness): randomised over many seeds where the fault is.

- a line that lost bytes in the receive buffer is never executed, and only such lines answer
  ``error:14``;
- no joint's plant angle leaves its limits by more than 0.1 degrees, whatever is commanded;
- nothing moves without a command: at power-up the measured position is held, and a joint
  outside its limits latches a limit fault with its drive off;
- the main loop never blocks: a ``G7`` that finds the queue full is answered at once;
- the control tick never overruns and never takes more than 200 µs, whatever the traffic.
"""

import re
import time

import numpy as np
import pytest
import serial

from mbotlib import redesign
from mbotlib.controller import protocol, traffic
from mbotlib.controller.sim import Simulator, run_script

LOWER = np.zeros(6)
UPPER = np.array([90.0, 45.0, 45.0, 90.0, 90.0, 90.0])
MARGIN_DEG = 0.1
WAIT = " \n"  # a blank line: no reply, so the harness's stdio mode waits quiet_ms


def _read_until(port, pattern, timeout=30.0):
    """Everything the controller sends until ``pattern`` (a regex) matches the received text."""
    received = b""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        received += port.read(port.in_waiting or 1)
        if re.search(pattern, received.decode("latin-1")):
            return received.decode("latin-1")
    raise AssertionError(f"no {pattern!r} within {timeout} s; received {received[-400:]!r}")


def _read_until_quiet(port, quiet=0.5, timeout=30.0):
    received = b""
    last = time.monotonic()
    while time.monotonic() - last < quiet:
        chunk = port.read(port.in_waiting or 1)
        if chunk:
            received += chunk
            last = time.monotonic()
        assert time.monotonic() - last < timeout
    return received.decode("latin-1")


def test_a_line_that_lost_bytes_never_runs():
    """Bursts of one-joint moves behind the help text (the firmware is busy writing 700 bytes
    while the 128-byte receive buffer overflows), ended by the lone ';' that MBot.synchronize
    sends: every reply is ``ok`` or ``error:14``, and every joint's target is a value that was
    sent (a damaged ``b80.125`` must never become 8.000)."""
    rng = np.random.default_rng(12)
    overflows = oks = 0
    with (
        Simulator(plant="hold") as simulator,
        serial.Serial(simulator.port, 57600, timeout=0.05) as port,
    ):
        port.write(b";")
        _read_until(port, r"ok\r\n$")
        sent = {j: {0.0} for j in range(1, 7)}
        for burst in range(12):
            lines = []
            for _ in range(int(rng.integers(30, 60))):
                joint = int(rng.integers(1, 7))
                value = round(float(rng.uniform(0.5, 44.5)), 2) + 0.005  # never a prefix of another
                sent[joint].add(value)
                lines.append(f"G4 a{joint} b{value:.3f};")
            port.write(b"G0;" + "".join(lines).encode() + b";")
            text = _read_until_quiet(port)
            # the sentinel, once the burst has been answered: a ';' ends a line that lost its own
            # (it answers error:14), then G5
            port.write(b";G5;")
            text += _read_until(port, r"\[offsets:[^\]]*\]\r\nok\r\n")
            replies = [line for line in text.split("\r\n") if protocol.is_terminal(line)]
            help_reply, burst_replies, sentinel = replies[0], replies[1:-1], replies[-1]
            assert help_reply == "ok" and sentinel == "ok"
            assert set(burst_replies) <= {"ok", "error:14 input overflow"}, burst_replies
            assert len(burst_replies) <= len(lines) + 2
            overflows += burst_replies.count("error:14 input overflow")
            oks += burst_replies.count("ok")
            port.write(b"?;")
            status = protocol.parse_status(_read_until(port, r">\r\nok\r\n$").split("\r\n")[-3])
            for j in range(6):
                assert round(status.targets[j], 3) in {round(v, 3) for v in sent[j + 1]}, (
                    burst,
                    j + 1,
                    status.targets[j],
                )
    assert overflows > 0 and oks > 0  # the bursts did overflow the buffer, and intact lines ran


def _random_motion(rng, steps):
    """A random command sequence aimed at the limits: full-range G3, G4 steps into a limit,
    G7 ramps to the limits, and rests, each followed by a random wait."""
    script = []
    for _ in range(steps):
        kind = rng.integers(0, 4)
        if kind == 0:
            corner = np.where(rng.random(6) < 0.5, LOWER, UPPER)
            script.append(protocol.all_joints_command(corner) + "\n")
        elif kind == 1:
            joint = int(rng.integers(1, 7))
            limit = UPPER[joint - 1] if rng.random() < 0.5 else LOWER[joint - 1]
            script.append(protocol.one_joint_command(joint, limit) + "\n")
        elif kind == 2:  # some end at a limit, some short of it
            at_upper = rng.random(6) < 0.5
            inward = np.where(rng.random(6) < 0.3, 0.0, rng.uniform(0, 10, 6))
            end = np.where(at_upper, UPPER - inward, LOWER + inward)
            script.append(protocol.segment_command(end, float(rng.uniform(0.2, 2.0))) + "\n")
        script += [WAIT] * int(rng.integers(1, 12))
    return script


@pytest.mark.parametrize("drawn", [False, True], ids=["mean-drives", "drawn-drives"])
@pytest.mark.parametrize("seed", range(4))
def test_no_joint_leaves_its_limits(seed, drawn):
    """Also on drives drawn as the redesign's robustness checks draw them (inertia over the
    workspace, friction and k_m +-20 %): the redesign reaches targets at a limit as commanded,
    without an inset, and must not carry a joint past it."""
    rng = np.random.default_rng(100 + seed)
    script = _random_motion(rng, 8)
    drives = [redesign.random_drive(j, rng, spread=0.2) for j in range(1, 7)] if drawn else None
    run = run_script(script, quiet_ms=50, trace=True, drives=drives)
    replies = run.output.splitlines()
    commands = [line for line in script if line != WAIT]
    assert len(replies) == len(commands)
    # only a ramp too fast into a limit is refused
    for command, reply in zip(commands, replies, strict=True):
        assert reply == "ok" or (command.startswith("G7") and reply.endswith(" at speed)")), reply
    assert replies.count("ok") >= len(replies) // 2
    theta = np.degrees(run.trace.theta)
    assert theta.shape[0] > 1000
    over = np.max(theta - UPPER)
    under = np.max(LOWER - theta)
    assert over <= MARGIN_DEG and under <= MARGIN_DEG, (over, under)


@pytest.mark.parametrize("seed", range(3))
def test_nothing_moves_without_a_command_at_power_up(seed):
    """Random start poses, some inside the limits and some outside (or read outside through a
    wrong calibration): the joints stay where they are; outside, a limit fault latches and
    motion is refused until the joint is back inside and Ctrl-X clears the latch."""
    rng = np.random.default_rng(200 + seed)
    pose = rng.uniform(LOWER + 1, UPPER - 1)
    outside = int(rng.integers(0, 6))
    pose[outside] = UPPER[outside] + rng.uniform(5, 80) if seed % 2 else -rng.uniform(5, 80)
    run = run_script(
        [WAIT, "?;\n"] + [WAIT] * 10 + ["G4 a1 b1;\n", "?;\n"], pose=pose, quiet_ms=50, trace=True
    )
    lines = run.output.splitlines()
    status = protocol.parse_status(lines[0])
    assert status.state == "fault" and status.fault_kinds[outside] == 4
    assert np.allclose(status.positions, pose, atol=0.05)
    assert lines[2].startswith("error:15 ")
    theta = np.degrees(run.trace.theta)
    assert np.max(np.abs(theta - pose)) < 0.05  # never driven
    inside = pose.copy()
    inside[outside] = 10.0
    run = run_script([WAIT, "?;\n"] + [WAIT] * 10 + ["?;\n"], pose=inside, quiet_ms=50, trace=True)
    first = protocol.parse_status(run.output.splitlines()[0])
    assert first.state == "idle" and np.allclose(first.targets, inside, atol=0.05)
    assert np.max(np.abs(np.degrees(run.trace.theta) - inside)) < 0.05


@pytest.mark.parametrize("seed", range(3))
def test_a_full_queue_answers_at_once_and_status_always_answers(seed):
    rng = np.random.default_rng(300 + seed)
    segments = [
        protocol.segment_command(rng.uniform(LOWER, UPPER), float(rng.uniform(20, 60)), more=True)
        + "\n"
        for _ in range(9)
    ]
    run = run_script(segments + ["?;\n"], quiet_ms=50)
    lines = run.output.splitlines()
    assert lines[:8] == ["ok"] * 8
    assert lines[8] == "error:16 queue full"
    status = protocol.parse_status(lines[9])
    assert status.queued == 8 and lines[10] == "ok"
    assert run.report["simulated_s"] < 2.0


def test_the_sampling_instant_stays_on_its_grid_whatever_the_critical_sections():
    """The planner's longest critical sections (a move handed over from a move in progress, the
    holds a stop left pending) aimed at many phases of the period: no sampling instant leaves
    its 12,800-cycle grid (a late one shows as one period short and one long), and the window
    holds the worst entry of the parts measured here."""
    run = run_script(traffic.critical_section_script(), quiet_ms=5)
    tick = run.tick_us()
    assert run.output.count("ok") == 78 and "error" not in run.output
    assert tick["period_min"] == tick["period_max"] == 800.0, tick
    assert tick["sync_margin_min"] > 0, tick


def test_the_tick_never_overruns_under_hostile_traffic():
    """Every command, malformed lines, garbage, real-time bytes anywhere (also mid-line),
    status queries, over six seeds (the runs the Chapter 5 figures come from): the sampling
    instant stays on its 12,800-cycle grid (no overrun), and no tick takes more than 200 µs.
    The synchronising spin's window holds the latest entry the measured parts allow (the
    longest other interrupt, then the main loop's longest critical section), not only the
    entries these runs happened to produce."""
    tick, runs = traffic.tick_under_hostile_traffic()
    assert tick["period_min"] == tick["period_max"] == 800.0
    assert tick["sync_margin_min"] > 0, tick
    assert tick["duration_max"] <= 200.0, tick
    for run in runs:
        status = protocol.parse_status(
            [line for line in run.output.splitlines() if line.startswith("<")][-1]
        )
        assert not status.flags & 4  # the firmware's own overrun flag
