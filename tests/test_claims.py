"""The reproduction ledger: consistent, asserted by the notebooks, and able to fail."""

import json
import re
from pathlib import Path

import pytest

from mbotlib import claims
from mbotlib.claims import ClaimError

ROOT = Path(__file__).resolve().parent.parent


def test_ledger_is_consistent():
    ledger = claims.load_ledger()
    assert ledger, "the ledger is empty"
    problems = {cid: c.problems() for cid, c in ledger.items() if c.problems()}
    assert not problems


def _notebook_sources():
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(path.read_text())["cells"]
        yield path, "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")


def _quoted_ids(source):
    return set(re.findall(r"""["']((?:ch\d|app[A-D]|front)\.[\w.\-]+)["']""", source))


def test_every_claim_is_named_by_a_notebook():
    """Each claim id appears literally in a notebook (which passes it to ``claims.check``;
    the notebooks run under nbval, where an unchecked or failing claim fails the run)."""
    named = set()
    for _, source in _notebook_sources():
        named |= _quoted_ids(source)
    missing = sorted(set(claims.load_ledger()) - named)
    assert not missing, f"claims no notebook names: {missing}"


def test_every_named_claim_exists():
    ledger = claims.load_ledger()
    for path, source in _notebook_sources():
        for cid in _quoted_ids(source):
            assert cid in ledger, f"{path.name} names unknown claim {cid!r}"


LEDGER = """\
chapter: "9"
title: Test
claims:
- id: t.good
  source: "Eq. (1)"
  quantity: q
  unit: mm
  thesis: 10.0
  ours: 10.02
  tolerance: {rel: 0.01}
  status: reproduced
- id: t.bad
  source: "Eq. (2)"
  quantity: q
  unit: mm
  thesis: 10.0
  ours: 12.0
  tolerance: {rel: 0.01}
  status: reproduced
- id: t.dev
  source: "Eq. (3)"
  quantity: q
  unit: mm
  thesis: [1.0, 2.0]
  ours: [1.0, 2.5]
  tolerance: {abs: 0.1}
  status: deviates
  note: a typo in the thesis
- id: t.nr
  source: "Fig. 1"
  quantity: measured curve
  unit: "-"
  thesis: 1.0
  tolerance: {}
  status: not-reproducible
  note: raw data not published
- id: t.bound
  source: "§9"
  quantity: error below 2
  unit: rad
  kind: upper-bound
  thesis: 2.0
  ours: 1.5
  tolerance: {}
  status: reproduced
- id: t.expr
  source: "Eq. (4)"
  quantity: identity
  unit: "-"
  kind: expression
  thesis: "sin(x)**2 + cos(x)**2"
  ours: "1"
  tolerance: {}
  status: reproduced
"""


@pytest.fixture
def ledger_dir(tmp_path, monkeypatch):
    (tmp_path / "test.yaml").write_text(LEDGER)
    monkeypatch.setattr(claims, "CLAIMS_DIR", tmp_path)
    monkeypatch.delenv(claims.RECORD_ENV, raising=False)
    claims._ledger_cached.cache_clear()
    yield tmp_path
    claims._ledger_cached.cache_clear()


def test_check_passes_and_regresses(ledger_dir):
    assert claims.check("t.good", 10.02).status == "reproduced"
    with pytest.raises(ClaimError, match="no longer matches"):
        claims.check("t.good", 10.5)


def test_check_rejects_inconsistent_status(ledger_dir):
    with pytest.raises(ClaimError, match="make it 'deviates'"):
        claims.check("t.bad", 12.0)


def test_lists_expressions_and_not_reproducible(ledger_dir):
    assert claims.check("t.dev", [1.0, 2.5]).status == "deviates"
    assert claims.check("t.expr", "1").status == "reproduced"
    assert claims.check("t.bound", 1.5).status == "reproduced"
    assert claims.get("t.bound").expected_status() == "reproduced"
    assert claims.check("t.nr", None).status == "not-reproducible"
    with pytest.raises(ClaimError, match="no value given"):
        claims.check("t.good", None)
    with pytest.raises(KeyError, match="no claim"):
        claims.check("t.unknown", 1.0)


def test_record_mode_writes_ours_and_status(ledger_dir, monkeypatch):
    monkeypatch.setenv(claims.RECORD_ENV, "1")
    claims.check("t.bad", 10.01)
    monkeypatch.delenv(claims.RECORD_ENV)
    claims._ledger_cached.cache_clear()
    claim = claims.check("t.bad", 10.01)
    assert claim.ours == 10.01 and claim.status == "reproduced"


def test_recording_a_residual_is_deterministic(ledger_dir, monkeypatch):
    """A residual at floating-point noise (it differs with memory alignment, SIMD kernels and
    BLAS threads) records the same ``ours`` whatever the noise: the ledger file is the same
    after every `make ledger`."""
    (ledger_dir / "residual.yaml").write_text(
        "chapter: '9'\ntitle: T\nclaims:\n- id: t.residual\n  source: Eq. (5)\n"
        "  quantity: residual of an identity\n  unit: m\n  thesis: 0.0\n  ours: 0.0\n"
        "  tolerance: {abs: 1.0e-12}\n  regression: {abs: 1.0e-10}\n  status: reproduced\n")
    claims._ledger_cached.cache_clear()
    monkeypatch.setenv(claims.RECORD_ENV, "1")
    recorded = []
    for residue in (5.50250695195e-22, 3.55075907117e-22, -2e-13):
        claims.check("t.residual", residue)
        recorded.append((ledger_dir / "residual.yaml").read_text())
    assert recorded[0] == recorded[1] == recorded[2]
    monkeypatch.delenv(claims.RECORD_ENV)
    claims._ledger_cached.cache_clear()
    assert claims.check("t.residual", 1e-20).ours == 0.0
    assert claims.check("t.residual", 1e-20).status == "reproduced"


def test_deviation_needs_a_note(tmp_path):
    (tmp_path / "x.yaml").write_text(LEDGER.replace("  note: a typo in the thesis\n", ""))
    ledger = claims.load_ledger(tmp_path)
    assert any("needs a note" in p for p in ledger["t.dev"].problems())


def test_malformed_ledger(tmp_path):
    (tmp_path / "x.yaml").write_text(LEDGER.replace("  tolerance: {rel: 0.01}\n", "", 1))
    with pytest.raises(claims.DataError, match=r"t.good.*missing field\(s\) \['tolerance'\]"):
        claims.load_ledger(tmp_path)
    (tmp_path / "x.yaml").write_text(LEDGER + LEDGER.split("claims:\n")[1])
    with pytest.raises(claims.DataError, match="also in"):
        claims.load_ledger(tmp_path)


def test_counts_and_cli(ledger_dir, capsys):
    by_status, by_chapter = claims.counts()
    assert by_status["reproduced"] == 4 and by_chapter["9"]["deviates"] == 1
    assert claims.main([]) == 1  # t.bad is inconsistent
    assert "PROBLEM t.bad" in capsys.readouterr().out


def test_chapter_names_and_counts_table(ledger_dir):
    assert claims.chapter_name("4") == "Chapter 4: Controller design"
    assert claims.chapter_name("A") == "Appendix A: Drive parameter identification"
    assert claims.chapter_name("9") == "Chapter 9"
    table = claims.counts_table().splitlines()
    assert table[2] == "| Chapter 9 | 4 | 1 | 1 | 6 |"
    assert table[-1] == "| **all** | **4** | **1** | **1** | **6** |"
