"""A non-editable install works outside a clone: the wheel carries the thesis data (the URDF
included), and ``kinematics.fkine`` runs from it (``pip install .`` used to raise
``DataError``)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: What a source distribution of mbotlib holds.
SOURCES = ("pyproject.toml", "setup.py", "README.md", "LICENSE", "mbotlib", "data")


#: What setuptools prints when the configuration uses something it deprecates (the licence
#: as a TOML table, data directories left out of ``packages``, ...).
DEPRECATED = re.compile(r"^.*(DeprecationWarning|_Warning|is deprecated).*$", re.MULTILINE)


@pytest.fixture(scope="module")
def build(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    """The wheel of a copy of the sources (no build/ left in the clone), built offline with
    the environment's setuptools, and what the build printed."""
    source = tmp_path_factory.mktemp("source")
    for name in SOURCES:
        copy = shutil.copytree if (ROOT / name).is_dir() else shutil.copy2
        copy(ROOT / name, source / name)
    out = tmp_path_factory.mktemp("wheel")
    result = subprocess.run([sys.executable, "-m", "pip", "wheel", "-v", "--no-deps",
                             "--no-build-isolation", "--no-index", "-w", str(out), str(source)],
                            check=True, cwd=out, capture_output=True, text=True)
    (found,) = out.glob("mbotlib-*.whl")
    return found, result.stdout + result.stderr


@pytest.fixture(scope="module")
def wheel(build: tuple[Path, str]) -> Path:
    return build[0]


def test_the_build_warns_of_nothing_deprecated(build: tuple[Path, str]) -> None:
    found = [m.group(0).strip() for m in DEPRECATED.finditer(build[1])]
    assert not found, found


def test_the_wheel_declares_its_licence(wheel: Path) -> None:
    wheel_zip = zipfile.ZipFile(wheel)
    (metadata,) = [n for n in wheel_zip.namelist() if n.endswith(".dist-info/METADATA")]
    text = wheel_zip.read(metadata).decode()
    assert "License-Expression: MIT" in text and "License-File: LICENSE" in text
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in wheel_zip.namelist())


def test_the_wheel_carries_the_data_and_not_the_firmware(wheel: Path) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    data = sorted(p.relative_to(ROOT / "data").as_posix()
                  for p in (ROOT / "data").rglob("*") if p.is_file())
    missing = [d for d in data if f"mbotlib/_data/{d}" not in names]
    assert not missing, f"data files not in the wheel: {missing}"
    assert not [n for n in names if n.startswith("firmware/")]


def test_an_installed_mbotlib_runs_fkine_outside_a_clone(wheel: Path, tmp_path: Path) -> None:
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-index",
                    "--target", str(site), str(wheel)], check=True, cwd=tmp_path)
    script = ("import mbotlib, mbotlib.data as d; from mbotlib import kinematics, urdf; "
              "import numpy as np; T = kinematics.fkine([0] * 6); "
              "print(mbotlib.__file__); print(d.data_dir()); print(np.isfinite(T).all()); "
              "print(urdf.shipped_file().read_text() == urdf.document())")
    # The installed copy comes first on the path, before the environment's (editable) one.
    env = {**os.environ, "PYTHONPATH": str(site)}
    result = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
    module, data_dir, finite, urdf_shipped = result.stdout.split()
    assert Path(module).is_relative_to(site) and Path(data_dir) == site / "mbotlib" / "_data"
    assert finite == "True"
    assert urdf_shipped == "True"   # the installed mbot.urdf, and the generator runs there
