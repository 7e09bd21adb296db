"""The committed notebooks: nbval's markers are cell tags, not comments the reader sees, and
only the cells nbval compares keep their outputs (``tools/notebook.py execute``)."""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) + sorted((ROOT / "book").glob("*.ipynb"))
CHECK_TAG = "nbval-check-output"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_nbval_markers_are_tags_and_only_checked_cells_keep_outputs(path: Path) -> None:
    problems = []
    for number, cell in enumerate(nbformat.read(path, as_version=4).cells, start=1):
        if cell.cell_type != "code":
            continue
        if any(line.strip().startswith("# NBVAL_") for line in cell.source.splitlines()):
            problems.append(f"cell {number}: an nbval comment in the source (use the cell tag)")
        if cell.outputs and CHECK_TAG not in cell.metadata.get("tags", []):
            problems.append(f"cell {number}: stored outputs but no {CHECK_TAG!r} tag")
    assert not problems, f"{path.name}: " + "; ".join(problems)


def test_the_chapters_have_checked_cells() -> None:
    tagged = sum(CHECK_TAG in cell.metadata.get("tags", [])
                 for path in NOTEBOOKS for cell in nbformat.read(path, as_version=4).cells)
    assert tagged >= 50, tagged
