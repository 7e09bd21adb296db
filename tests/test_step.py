"""tools/step.sh, the frame of each step of `make test`: it names the step, its wall time and the
CPU time of its own processes (not a previous step's), and on a failure the command that reruns
it."""

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STEP = ROOT / "tools" / "step.sh"
#: One second of CPU time.
BUSY = ("python3 -c 'import time\nt = time.process_time()\n"
        "while time.process_time() - t < 1.0: pass'")


def _lane(*steps: str) -> str:
    """Steps joined by && in one shell, as tools/together.sh runs a lane."""
    return subprocess.run(["bash", "-c", " && ".join(steps)], capture_output=True, text=True,
                          check=False).stdout


def _cpu(output: str, number: str) -> int:
    match = re.search(rf"==> \[{number}\] .*: passed in \d+ s \(CPU (\d+) s\)", output)
    assert match, output
    return int(match[1])


def test_a_step_counts_its_own_cpu_time_not_the_previous_steps():
    out = _lane(f'{STEP} 1/2 busy "busy" {BUSY}', f'{STEP} 2/2 idle "sleep" sleep 0.2')
    assert _cpu(out, "1/2") == 1, out
    assert _cpu(out, "2/2") == 0, out


def test_a_failing_step_names_itself_and_the_command_that_reruns_it():
    result = subprocess.run(["bash", "-c", f'{STEP} 3/9 "a failing step" "rerun me" false'],
                            capture_output=True, text=True, check=False)
    assert result.returncode == 1
    assert "==> FAILED at step [3/9] a failing step (exit status 1" in result.stderr
    assert "==> rerun this step with: rerun me" in result.stderr
