"""``mbot``: the robot controller from the command line, on hardware or in simulation.

    mbot --port /dev/ttyUSB0 joints 15 30 0 90 0 60
    mbot --sim status
    mbot --sim                      # an interactive prompt: type commands, `!` stops

Commands: help, status, base Q1 Q2 Q3, upper Q4 Q5 Q6, joints Q1..Q6, joint J Q, offsets,
calibrate J OFFSET, stop, resume, reset, send LINE.  Angles in degrees.  The exit status is 0
when the controller answered ``ok``, 1 on an ``error:`` reply, 2 on a usage or connection error.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
from collections.abc import Callable, Iterator
from typing import TextIO

from . import protocol
from .client import MBot, MBotError, MBotTimeout
from .sim import Simulator, SimulatorError

#: command name -> (number of arguments, wire text built from them)
COMMANDS: dict[str, tuple[int, Callable[..., str]]] = {
    "help": (0, protocol.help_command),
    "status": (0, lambda: protocol.STATUS_QUERY),
    "base": (3, protocol.base_joints_command),
    "upper": (3, protocol.upper_joints_command),
    "joints": (6, lambda *q: protocol.all_joints_command(q)),
    "joint": (2, lambda j, q: protocol.one_joint_command(int(j), q)),
    "offsets": (0, protocol.show_offsets_command),
    "calibrate": (2, lambda j, v: protocol.write_offset_command(int(j), v)),
}
REALTIME = {"stop": protocol.STOP, "resume": protocol.RESUME, "reset": protocol.RESET,
            "!": protocol.STOP, "~": protocol.RESUME}


def parse_arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="mbot", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--port", help="serial port of the controller")
    where.add_argument("--sim", action="store_true", help="start the simulated controller")
    parser.add_argument("--timeout", type=float, default=2.0, help="reply timeout [s]")
    parser.add_argument("--eeprom", help="with --sim: the file that keeps the EEPROM")
    parser.add_argument("command", nargs="?", help="see below; none for the interactive prompt")
    parser.add_argument("args", nargs="*", help="the command's arguments")
    return parser.parse_args(argv)


def wire_text(command: str, args: list[str]) -> str:
    """The line to send for a command name and its arguments (raises ValueError)."""
    if command == "send":
        if not args:
            raise ValueError("send needs the line to send, e.g. mbot send 'G5;'")
        return " ".join(args)
    if command not in COMMANDS:
        raise ValueError(f"unknown command {command!r}; commands: "
                         f"{', '.join([*COMMANDS, *REALTIME, 'send'])}")
    count, build = COMMANDS[command]
    if len(args) != count:
        raise ValueError(f"{command} takes {count} argument(s), got {len(args)}")
    try:
        values = [float(a) for a in args]
    except ValueError:
        raise ValueError(f"{command}: arguments must be numbers, got {args}") from None
    return build(*values)


def run_one(bot: MBot, command: str, args: list[str], out: TextIO) -> int:
    if command in REALTIME:
        bot.write_bytes(REALTIME[command])
        return 0
    reply = protocol.parse_reply(bot.send(wire_text(command, args)))
    out.write(reply.raw.replace("\r\n", "\n"))
    return 0 if reply.ok else 1


def interactive(bot: MBot, stdin: TextIO, out: TextIO) -> int:
    out.write("mbot: type commands (e.g. G0; or `status`), `!` stop, `~` resume, "
              "`reset`, Ctrl-D to quit\n")
    status = 0
    for raw in stdin:
        line = raw.strip()
        if not line:
            continue
        words = line.split()
        try:
            if words[0] in REALTIME or words[0] in COMMANDS or words[0] == "send":
                status = run_one(bot, words[0], words[1:], out)
            else:
                status = run_one(bot, "send", [line if line.endswith(";") else line + ";"], out)
        except (ValueError, protocol.ProtocolError, MBotTimeout) as error:
            out.write(f"mbot: {error}\n")
            status = 2
    return status


@contextlib.contextmanager
def _connection(options: argparse.Namespace) -> Iterator[MBot]:
    if options.sim:
        with Simulator(eeprom=options.eeprom, speed=1.0) as port:
            with MBot(port, options.timeout) as bot:
                yield bot
    else:
        with MBot(options.port, options.timeout) as bot:
            yield bot


def main(argv: list[str] | None = None, stdin: TextIO | None = None,
         out: TextIO | None = None) -> int:
    options = parse_arguments(argv)
    out = out or sys.stdout
    try:
        if options.command is not None and options.command not in REALTIME:
            wire_text(options.command, options.args)  # validate before connecting
        with _connection(options) as bot:
            if options.command is None:
                return interactive(bot, stdin or sys.stdin, out)
            return run_one(bot, options.command, options.args, out)
    except (ValueError, protocol.ProtocolError) as error:
        print(f"mbot: {error}", file=sys.stderr)
        return 2
    except (MBotTimeout, MBotError, SimulatorError, OSError) as error:
        print(f"mbot: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
