"""Importing mbotlib, and the notebooks' set-up, change no process-wide setting."""

import subprocess
import sys


def test_import_and_notebook_setup_leave_the_allocator_alone():
    code = ("import sys, mbotlib, mbotlib.kinematics, mbotlib.dynamics, mbotlib.workspace\n"
            "from mbotlib.presentation import plotting\n"
            "plotting.setup_notebook()\n"
            "print('mbotlib.runtime' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "False"
