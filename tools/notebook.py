#!/usr/bin/env python3
"""Author and execute the book's notebooks.

    tools/notebook.py from-script SRC.py DEST.ipynb   # percent-format script -> notebook
    tools/notebook.py to-script NB.ipynb SRC.py        # notebook -> percent-format script
    tools/notebook.py execute NB.ipynb [...]           # run in place, keep compared outputs

The committed notebooks keep only the outputs that nbval compares (cells tagged
``nbval-check-output``, in a script ``# %% tags=["nbval-check-output"]``); the book executes
them afresh, so figures are not stored twice.
The scripts are jupytext's percent format: ``# %%`` starts a code cell and
``# %% [markdown]`` a markdown cell whose lines are ``# ``-prefixed; a header may carry the
cell's metadata, e.g. ``# %% mystnb={"figure": {"caption": "Figure 2.3: ...", "name": "fig-2-3"}}``
(a figure caption in the book) or ``# %% tags=["hide-input"]``.  ``from-script`` onto an
existing notebook keeps the ids of the cells whose text did not change, so diffs stay small.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient

#: The cell tag that makes nbval compare a cell's output under ``--nbval-lax``.
CHECK_TAG = "nbval-check-output"
KERNEL = {"name": "python3", "display_name": "Python 3", "language": "python"}
#: The script carries the cells and their metadata (captions, tags), not the notebook's.
SCRIPT_FORMAT = {"extension": ".py", "format_name": "percent",
                 "notebook_metadata_filter": "-all", "cell_metadata_filter": "-execution"}


def _set_notebook_metadata(notebook: nbformat.NotebookNode) -> None:
    notebook.metadata = nbformat.from_dict({"kernelspec": KERNEL,
                                            "language_info": {"name": "python"}})


def from_script(src: Path, dest: Path) -> None:
    notebook = jupytext.read(src, fmt="py:percent")
    _set_notebook_metadata(notebook)
    notebook.nbformat, notebook.nbformat_minor = 4, 5
    previous: dict[tuple[str, str], list[str]] = {}
    if Path(dest).is_file():
        for cell in nbformat.read(dest, as_version=4).cells:
            previous.setdefault((cell.cell_type, cell.source), []).append(cell.id)
    for cell in notebook.cells:
        ids = previous.get((cell.cell_type, cell.source))
        if ids:
            cell.id = ids.pop(0)
        cell.metadata.pop("lines_to_next_cell", None)  # jupytext's spacing, not ours
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nbformat.validator.normalize(notebook)
    nbformat.write(notebook, dest)


def to_script(nb: Path, dest: Path) -> None:
    jupytext.write(nbformat.read(nb, as_version=4), dest, fmt=SCRIPT_FORMAT)


def coalesce_streams(outputs: list) -> list:
    """Consecutive outputs of the same stream as one: the kernel splits a cell's stdout into
    as many messages as its flush timer fired, which varies from run to run."""
    merged: list = []
    for output in outputs:
        previous = merged[-1] if merged else None
        if (output.output_type == "stream" and previous is not None
                and previous.output_type == "stream" and previous.name == output.name):
            previous.text += output.text
        else:
            merged.append(output)
    return merged


def execute(nb: Path) -> None:
    notebook = nbformat.read(nb, as_version=4)
    os.environ.setdefault("MPLBACKEND", "Agg")
    # Coalesced streams: how the kernel batches a cell's prints depends on the machine's load.
    NotebookClient(notebook, timeout=600, kernel_name="python3", coalesce_streams=True,
                   resources={"metadata": {"path": str(Path(nb).parent)}}).execute()
    count = 0
    for cell in notebook.cells:
        cell.metadata.pop("execution", None)
        if cell.cell_type != "code":
            continue
        count += 1
        # nbval refuses outputs of a cell without an execution count.
        cell.execution_count = count
        if CHECK_TAG not in cell.metadata.get("tags", []):
            cell.outputs = []
        cell.outputs = coalesce_streams(cell.outputs)
        for output in cell.outputs:
            if "execution_count" in output:
                output["execution_count"] = count
    _set_notebook_metadata(notebook)
    nbformat.write(notebook, nb)
    print(f"executed {nb}")


def main(argv: list[str]) -> int:
    if len(argv) == 3 and argv[0] == "from-script":
        from_script(Path(argv[1]), Path(argv[2]))
    elif len(argv) == 3 and argv[0] == "to-script":
        to_script(Path(argv[1]), Path(argv[2]))
    elif len(argv) >= 2 and argv[0] == "execute":
        for nb in argv[1:]:
            execute(Path(nb))
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
