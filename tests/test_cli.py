"""The ``mbot`` command: argument checks before any connection, the offline command list,
calibration on the simulated controller, and the real-time commands without a handshake."""

import pytest

from mbotlib.controller import cli


@pytest.mark.parametrize("argv, message", [
    (["--sim", "joint", "1.5", "5"], "integer"),
    (["--sim", "joint", "1e0", "5"], "integer"),
    (["--sim", "calibrate", "2.0", "1"], "integer"),
    (["--sim", "joint", "7", "5"], "joint must be"),
    (["--sim", "joint", "1"], "takes 2"),
    (["--sim", "joints", "1", "2", "3", "4", "5", "x"], "number"),
    (["--sim", "frobnicate"], "unknown command"),
])
def test_bad_arguments_are_refused_before_connecting(argv, message, capsys, monkeypatch):
    monkeypatch.setattr(cli, "Simulator", None)  # (connecting would fail differently)
    assert cli.main(argv) == 2
    assert message in capsys.readouterr().err


def test_help_needs_no_controller(capsys):
    assert cli.main(["help"]) == 0
    out = capsys.readouterr().out
    for command in [*cli.COMMANDS, "stop", "send"]:
        assert f"\n  {command}" in out
    with pytest.raises(SystemExit) as exit_:
        cli.main(["status"])  # anything else does need one
    assert exit_.value.code == 2


def test_description_is_plain_text(capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith("usage: mbot")
    for markup in ("``", ":func:", ":class:", ":data:", "::\n"):
        assert markup not in text
    assert "mbot help" in text and "--pose" in text


def test_calibration_from_the_cli_persists(tmp_path, capsys, rng):
    """Each --sim call is a power-up at the middle of the limits; --eeprom keeps G6's offsets."""
    eeprom = str(tmp_path / "eeprom.bin")
    offset = round(float(rng.uniform(0.5, 10)), 3)
    joint = int(rng.integers(1, 7))
    assert cli.main(["--sim", "--eeprom", eeprom, "calibrate", str(joint), str(offset)]) == 0
    assert capsys.readouterr().out == "ok\n"
    assert cli.main(["--sim", "--eeprom", eeprom, "offsets"]) == 0
    offsets = capsys.readouterr().out.splitlines()[0]
    expected = ["0.000"] * 6
    expected[joint - 1] = f"{offset:.3f}"
    assert offsets == f"[offsets:{','.join(expected)}]"
    # at the lower limit there is no room below it: the firmware refuses, the CLI says so
    assert cli.main(["--sim", "--pose", "0,0,0,0,0,0", "calibrate", "1", "2"]) == 1
    assert "error:9" in capsys.readouterr().out
