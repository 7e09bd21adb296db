"""The book's execution cache is keyed on everything the notebooks' outputs depend on: the
package, the data, the firmware the simulator runs, the pins, and the kernels' environment."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import execute_book  # noqa: E402


@pytest.fixture
def tree(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    for name in ("mbotlib/kinematics.py", "data/design.yaml", "firmware/mbot/src/core/planner.cpp",
                 "firmware/build/thesis/mbot.elf", "requirements.txt", "pyproject.toml"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(name)
    monkeypatch.setattr(execute_book, "ROOT", tmp_path)
    return tmp_path


def test_a_firmware_source_change_clears_the_cache(tree: Path) -> None:
    before = execute_book.inputs_hash({})
    (tree / "firmware/mbot/src/core/planner.cpp").write_text("changed")
    assert execute_book.inputs_hash({}) != before


def test_built_files_and_fuzzer_artefacts_do_not(tree: Path) -> None:
    before = execute_book.inputs_hash({})
    (tree / "firmware/build/thesis/mbot.elf").write_text("rebuilt")
    (tree / "firmware/crash-0123").write_text("a crash input")
    (tree / "mbotlib/__pycache__").mkdir()
    (tree / "mbotlib/__pycache__/kinematics.pyc").write_text("bytecode")
    assert execute_book.inputs_hash({}) == before


def test_the_kernels_environment_is_part_of_the_key(tree: Path) -> None:
    assert execute_book.inputs_hash({"A": "1"}) != execute_book.inputs_hash({"A": "2"})
