#!/usr/bin/env python3
"""Author and execute the book's notebooks.

    tools/notebook.py from-script SRC.py DEST.ipynb   # percent-format script -> notebook
    tools/notebook.py to-script NB.ipynb SRC.py        # notebook -> percent-format script
    tools/notebook.py execute NB.ipynb [...]           # run in place, keep compared outputs

The committed notebooks keep only the outputs that nbval compares (cells marked
``# NBVAL_CHECK_OUTPUT``); the book executes them afresh, so figures are not stored twice.
In a percent-format script, ``# %%`` starts a code cell and ``# %% [markdown]`` a markdown
cell whose lines are ``# ``-prefixed; either header may end with the cell's metadata as a
JSON object, e.g. ``# %% {"mystnb": {"figure": {"caption": "Figure 2.3: ...", "name": "fig-2-3"}}}``
(a figure caption in the book) or ``# %% {"tags": ["hide-input"]}``.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

CHECK_MARK = "# NBVAL_CHECK_OUTPUT"
KERNEL = {"name": "python3", "display_name": "Python 3", "language": "python"}


def _header(line: str) -> tuple[str, dict]:
    """The kind and metadata of a ``# %%`` header line."""
    rest = line[len("# %%"):].strip()
    kind = "code"
    if rest.startswith("[markdown]"):
        kind, rest = "markdown", rest[len("[markdown]"):].strip()
    return kind, (json.loads(rest) if rest else {})


def from_script(src: Path, dest: Path) -> None:
    cells, kind, metadata, lines = [], None, {}, []

    def flush() -> None:
        text = "\n".join(lines).strip("\n")
        if kind == "markdown":
            text = "\n".join(line[2:] if line.startswith("# ") else line.lstrip("#")
                             for line in text.splitlines())
            cells.append(nbformat.v4.new_markdown_cell(text, metadata=metadata))
        elif kind == "code" and text:
            cells.append(nbformat.v4.new_code_cell(text, metadata=metadata))

    for line in Path(src).read_text(encoding="utf-8").splitlines():
        if line.startswith("# %%"):
            flush()
            (kind, metadata), lines = _header(line), []
        elif kind is not None:
            lines.append(line)
    flush()
    notebook = nbformat.v4.new_notebook(cells=cells)
    notebook.metadata["kernelspec"] = KERNEL
    notebook.metadata["language_info"] = {"name": "python"}
    nbformat.write(notebook, dest)


def to_script(nb: Path, dest: Path) -> None:
    notebook = nbformat.read(nb, as_version=4)
    parts = []
    for cell in notebook.cells:
        meta = {k: v for k, v in cell.metadata.items() if k != "execution"}
        suffix = f" {json.dumps(meta, ensure_ascii=False)}" if meta else ""
        if cell.cell_type == "markdown":
            body = "\n".join(f"# {line}" if line else "#" for line in cell.source.splitlines())
            parts.append(f"# %% [markdown]{suffix}\n{body}")
        else:
            parts.append(f"# %%{suffix}\n{cell.source}")
    Path(dest).write_text("\n\n".join(parts) + "\n", encoding="utf-8")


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
    NotebookClient(notebook, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(Path(nb).parent)}}).execute()
    count = 0
    for cell in notebook.cells:
        cell.metadata.pop("execution", None)
        if cell.cell_type != "code":
            continue
        count += 1
        # nbval refuses outputs of a cell without an execution count.
        cell.execution_count = count
        if CHECK_MARK not in cell.source:
            cell.outputs = []
        cell.outputs = coalesce_streams(cell.outputs)
        for output in cell.outputs:
            if "execution_count" in output:
                output["execution_count"] = count
    notebook.metadata["kernelspec"] = KERNEL
    notebook.metadata["language_info"] = {"name": "python"}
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
