"""The pinned environments: requirements.txt (what `make test` and `make book` install) and
requirements-lab.txt (JupyterLab for `make lab`, kept out of the CI install) pin every package
exactly, and a package in both has the same version in both, so that installing JupyterLab
changes nothing the book, the notebooks or the tests run on."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
FILES = ("requirements.txt", "requirements-lab.txt")
#: An exact pin: ``name==version``, nothing else on the line.
PIN = re.compile(r"^(?P<name>[A-Za-z0-9][A-Za-z0-9._-]*)==(?P<version>[A-Za-z0-9.+!-]+)$")


def pins(text: str) -> dict[str, str]:
    """The pins of a requirements file, by canonical name; a line that is not a comment, blank
    or an exact pin raises ``ValueError``, as does a package pinned twice."""
    out: dict[str, str] = {}
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.startswith("#"):
            continue
        match = PIN.match(line)
        if match is None:
            raise ValueError(f"line {number} is not an exact pin `name==version`: {line!r}")
        name = canonicalize_name(match["name"])
        if name in out:
            raise ValueError(f"line {number}: {match['name']} is pinned twice")
        out[name] = match["version"]
    return out


def test_pins_rejects_what_is_not_an_exact_pin() -> None:
    assert pins("# c\n\nJinja2==3.1.6\njupyter_server==2.21.2\n") == {
        "jinja2": "3.1.6", "jupyter-server": "2.21.2"}
    for bad in ("jupyterlab>=4", "jupyterlab", "-r requirements.txt", "numpy==2.4.6 ; x",
                "a==1\nA==1"):
        with pytest.raises(ValueError):
            pins(bad)


@pytest.mark.parametrize("name", FILES)
def test_every_line_is_an_exact_pin(name: str) -> None:
    assert pins((ROOT / name).read_text(encoding="utf-8"))


def test_lab_agrees_with_the_book_on_every_shared_package() -> None:
    book, lab = (pins((ROOT / name).read_text(encoding="utf-8")) for name in FILES)
    differ = {n: (book[n], lab[n]) for n in book.keys() & lab.keys() if book[n] != lab[n]}
    assert not differ, f"pinned differently (requirements.txt, requirements-lab.txt): {differ}"
    assert "jupyterlab" in lab and "jupyterlab" not in book
    # JupyterLab's kernel is the book's: the same ipykernel and IPython.
    assert {"ipykernel", "ipython", "jupyter-client"} <= book.keys() & lab.keys()
