"""nbval's checks on notebooks that were already executed: a pytest plugin.

    python -m pytest -p no:nbval -p nbval_executed --nbval-lax --nbval-executed CACHE notebooks

nbval runs each notebook in a kernel and compares the outputs of the checked cells with the
committed ones.  This plugin is nbval with the kernel replaced by the outputs that an
execution into a jupyter-cache cache recorded (the book's, ``tools/execute_book.py``), so that
a notebook run once for the book is also checked: nbval collects the cells and reads their
markers, and nbval's own ``compare_outputs`` (the same skipped keys, sanitizers and stream
handling) compares them.  A notebook with no execution in the cache that matches its code
cells fails; so does a cell whose execution raised, unless it is marked to raise.

One difference from nbval's kernel: the book's kernels draw figures inline, where nbval's (on
Agg) leave no output at all.  A figure (a display of an ``image/png``, whose ``text/plain`` is
``<Figure size ...>``) is therefore taken out before the comparison, as if drawn on Agg; nbval
never compares images, and the text of a checked cell is compared as it is.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import nbformat
import pytest
from jupyter_cache import get_cache
from nbval import plugin as nbval


def pytest_addoption(parser: pytest.Parser) -> None:
    nbval.pytest_addoption(parser)
    parser.getgroup("nbval").addoption(
        "--nbval-executed", metavar="CACHE",
        help="the jupyter-cache directory whose executions stand in for nbval's kernel")


def pytest_configure(config: pytest.Config) -> None:
    nbval.pytest_configure(config)
    if not (config.option.nbval or config.option.nbval_lax) or not config.option.nbval_executed:
        raise pytest.UsageError("nbval_executed needs --nbval-executed CACHE and --nbval or "
                                "--nbval-lax")


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> ExecutedNbFile | None:
    if file_path.suffix == ".ipynb":
        return ExecutedNbFile.from_parent(parent, path=file_path)
    return None


class ExecutedNbFile(nbval.IPyNbFile):
    """A notebook whose cells are checked against its execution in the cache."""

    executed: list[Any]  # the executed code cells, in order

    def collect(self) -> Iterator[ExecutedNbCell]:
        for cell in super().collect():
            yield ExecutedNbCell.from_parent(self, name=cell.name, cell_num=cell.cell_num,
                                             cell=cell.cell, options=cell.options)

    def setup(self) -> None:
        cache = get_cache(self.config.option.nbval_executed)
        try:
            _, merged = cache.merge_match_into_notebook(nbformat.read(self.path, as_version=4))
        except KeyError:
            raise RuntimeError(f"{self.path.name}: the cache {self.config.option.nbval_executed} "
                               "holds no execution of these code cells") from None
        self.executed = [cell for cell in merged.cells if cell.cell_type == "code"]
        self.setup_sanitize_files()

    def teardown(self) -> None:
        pass


class ExecutedNbCell(nbval.IPyNbCell):
    """One code cell: its recorded outputs go through the end of nbval's ``runtest``."""

    def runtest(self) -> None:
        if self.options["skip"]:
            pytest.skip()
        outs = [copy.deepcopy(out) for out in self.parent.executed[self.cell_num].outputs
                if not _is_inline_figure(out)]
        errors = [out for out in outs if out.output_type == "error"]
        if errors and not self.options["check_exception"]:
            self.raise_cell_error("Cell execution caused an exception",
                                  "\n" + "\n".join(errors[0].traceback))
        outs = nbval.coalesce_streams(outs)
        unrun = self.cell.execution_count is None
        if unrun and self.cell.outputs:
            self.raise_cell_error("Unrun reference cell has outputs")
        if (self.options["check"] and not unrun
                and not self.compare_outputs(outs, nbval.coalesce_streams(self.cell.outputs))):
            self.raise_cell_error("Cell outputs differ", "\n".join(self.comparison_traceback))


def _is_inline_figure(output: Any) -> bool:
    """A matplotlib figure that the inline backend displayed."""
    data = output.get("data", {})
    return (output.output_type == "display_data" and "image/png" in data
            and str(data.get("text/plain", "")).startswith("<Figure size "))
