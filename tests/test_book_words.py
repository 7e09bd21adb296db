"""The book speaks of the project alone: no words about how it was made (leads, issues,
sessions, ...) in the notebooks, the book's pages, the ledger notes they show, the benchmarks
or the README."""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
PROCESS_WORDS = re.compile(
    r"\bthe\s+lead\b|\blead's\b|\bissues?\s+#?\d+|\b(?:the|this)\s+issue(?:'s)?\b|"
    r"\bsessions?\b|\bthis\s+work\b|\bpull\s+request\b|\bPR\s+#?\d+|\bthe\s+brief\b|\bengineers?\b|"
    r"\breviewers?\b|\btickets?\b|\bbacklog\b|\bsprint\b", re.IGNORECASE)


def _notebook_text(path: Path) -> str:
    notebook = nbformat.read(path, as_version=4)
    parts = [cell.source for cell in notebook.cells]
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            parts.append(output.get("text", "") if "text" in output else
                         str(output.get("data", {}).get("text/markdown", "")))
    return "\n".join(parts)


def _ledger_text(path: Path) -> str:
    entries = yaml.safe_load(path.read_text(encoding="utf-8"))["claims"]
    return "\n".join(str(entry.get(key, "")) for entry in entries
                     for key in ("quantity", "note", "evidence"))


def _sources() -> list[Path]:
    return sorted([*ROOT.glob("notebooks/*.ipynb"), *ROOT.glob("book/**/*.ipynb"),
                   *ROOT.glob("book/**/*.md"), *ROOT.glob("data/claims/*.yaml"),
                   *ROOT.glob("benchmarks/*.py"), ROOT / "README.md", ROOT / "_toc.yml",
                   ROOT / "_config.yml"])


def text_of(path: Path) -> str:
    if path.suffix == ".ipynb":
        return _notebook_text(path)
    if path.parent.name == "claims":
        return _ledger_text(path)
    return path.read_text(encoding="utf-8")


def test_the_pattern_catches_words_about_the_making():
    for phrase in ("the lead's Chapter 2 claim", "the issue's target for this work",
                   "Before this work (issue 6)", "Targets (issue 7)", "A live session"):
        assert PROCESS_WORDS.search(phrase), phrase
    for phrase in ("lead screw", "Department of Electrical Engineering", "issued commands",
                   "the thesis's work", "leading digit"):
        assert not PROCESS_WORDS.search(phrase), phrase


@pytest.mark.parametrize("path", _sources(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_words_about_how_the_project_was_made(path):
    found = sorted({m.group(0) for m in PROCESS_WORDS.finditer(text_of(path))})
    assert not found, f"{path.relative_to(ROOT)}: {found}"
