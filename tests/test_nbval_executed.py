"""The portability check compares the book's executions with the committed outputs by nbval's
rules (tools/nbval_executed.py): it passes on equal outputs and fails on a differing one, a
raising cell, or a notebook the cache holds no execution of."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import nbformat
import pytest
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor

TOOLS = Path(__file__).resolve().parent.parent / "tools"
#: What the checked cell prints: an environment variable, so that the executing environment
#: decides whether the check passes (as the portable code paths would).
VARIABLE = "MBOT_NBVAL_EXECUTED_VALUE"


def _notebook(path: Path, committed: str, extra: str = "") -> Path:
    """A notebook with an unchecked cell, then a checked one printing VARIABLE, committed as
    printing ``committed``."""
    checked = nbformat.v4.new_code_cell(
        f"import os\nprint(os.environ.get({VARIABLE!r}, 'unset'))",
        metadata={"tags": ["nbval-check-output"]}, execution_count=2,
        outputs=[nbformat.v4.new_output("stream", name="stdout", text=committed + "\n")])
    free = nbformat.v4.new_code_cell(f"print('not compared'){extra}", execution_count=1)
    nbformat.write(nbformat.v4.new_notebook(cells=[free, checked]), path)
    return path


def _execute(notebook: Path, cache_dir: Path, value: str | None) -> None:
    cache = get_cache(cache_dir)
    cache.add_nb_to_project(str(notebook))
    with pytest.MonkeyPatch.context() as env:  # the kernel inherits this process's environment
        if value is None:
            env.delenv(VARIABLE, raising=False)
        else:
            env.setenv(VARIABLE, value)
        result = load_executor("local-serial", cache).run_and_cache(
            filter_uris=[str(notebook)], timeout=120, allow_errors=True)
    assert result.succeeded == [str(notebook)]


def _check(notebook: Path, cache_dir: Path, capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    """Run the plugin on ``notebook`` in this process: (exit status, what pytest printed)."""
    sys.path.insert(0, str(TOOLS))
    try:
        plugin = importlib.import_module("nbval_executed")
    finally:
        sys.path.remove(str(TOOLS))
    capsys.readouterr()
    status = pytest.main(["-p", "no:nbval", "-p", "no:randomly", "-p", "no:cacheprovider",
                          "-p", "no:xdist", "--nbval-lax", "--nbval-executed", str(cache_dir),
                          "--rootdir", str(notebook.parent), str(notebook)], plugins=[plugin])
    return int(status), capsys.readouterr().out


def _executed(root: Path, value: str | None) -> tuple[Path, Path]:
    """A notebook committed as printing 'unset', executed where VARIABLE is ``value``."""
    notebook = _notebook(root / "check.ipynb", "unset")
    _execute(notebook, root / "cache", value)
    return notebook, root / "cache"


@pytest.fixture(scope="module")
def executed_as_committed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    return _executed(tmp_path_factory.mktemp("as_committed"), None)


@pytest.fixture(scope="module")
def executed_elsewhere(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    return _executed(tmp_path_factory.mktemp("elsewhere"), "other")


def test_equal_outputs_pass(executed_as_committed: tuple[Path, Path],
                            capsys: pytest.CaptureFixture[str]) -> None:
    status, out = _check(*executed_as_committed, capsys)
    assert status == 0, out
    assert "2 passed" in out


def test_an_output_the_environment_changed_fails(executed_elsewhere: tuple[Path, Path],
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    status, out = _check(*executed_elsewhere, capsys)
    assert status == 1, out
    assert "Cell outputs differ" in out and "other" in out
    assert "1 failed, 1 passed" in out


def test_a_perturbed_committed_output_fails(executed_as_committed: tuple[Path, Path],
                                            tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    perturbed = _notebook(tmp_path / "check.ipynb", "unset.")  # the same code, another output
    status, out = _check(perturbed, executed_as_committed[1], capsys)
    assert status == 1 and "Cell outputs differ" in out, out


def test_a_raising_cell_fails(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    notebook = _notebook(tmp_path / "check.ipynb", "unset", extra="\nraise ValueError('boom')")
    _execute(notebook, tmp_path / "cache", None)
    status, out = _check(notebook, tmp_path / "cache", capsys)
    assert status == 1, out
    assert "Cell execution caused an exception" in out and "boom" in out


def test_a_notebook_changed_since_its_execution_fails(
        executed_as_committed: tuple[Path, Path], tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    changed = _notebook(tmp_path / "check.ipynb", "unset", extra="  # edited")
    status, out = _check(changed, executed_as_committed[1], capsys)
    assert status == 1, out
    assert "holds no execution of these code cells" in out
