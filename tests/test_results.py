"""data/results.yaml: our own system's results (beyond the thesis), with the ledger's mechanism."""

from pathlib import Path

import pytest

from mbotlib import claims
from mbotlib.data import DataError
from mbotlib.presentation import ledger_tables
from mbotlib.results import check_result, load_results


def test_results_are_consistent_and_all_checked():
    results = load_results()
    assert results and not {rid: r.problems() for rid, r in results.items() if r.problems()}
    notebook = (Path(__file__).resolve().parent.parent / "notebooks" /
                "ch08_controller_redesign.ipynb").read_text(encoding="utf-8")
    # checked literally, or in a loop over f"<prefix>.{key}"
    assert all(rid in notebook or rid.rsplit(".", 1)[0] + ".{" in notebook for rid in results)
    assert "| `r8.fig6_8.position_error` |" in ledger_tables.results_table(results)


def test_a_regression_fails():
    result = load_results()["r8.fig6_8.position_error"]
    assert check_result(result.id, result.ours) is not None
    with pytest.raises(claims.ClaimError, match="no longer matches"):
        check_result(result.id, result.ours + 1e-3)
    with pytest.raises(KeyError):
        check_result("r8.no_such_result", 1.0)


def test_malformed_results_are_refused(tmp_path):
    bad = tmp_path / "results.yaml"
    bad.write_text("results:\n- {id: x, source: s, quantity: q, unit: '-', thesis: 1, "
                   "tolerance: {abs: 0}, status: meets}\n")
    with pytest.raises(DataError, match="target"):
        load_results(bad)
    bad.write_text("results:\n- {id: x, source: s, quantity: q, unit: '-', target: 1, "
                   "tolerance: {abs: 0}, status: reproduced}\n")
    with pytest.raises(DataError, match="status"):
        load_results(bad)
    bad.write_text("results: [\n")
    with pytest.raises(DataError, match="YAML"):
        load_results(bad)


def test_the_summary_states_the_tolerance_a_target_is_held_to():
    held = load_results()["r8.linear.overshoot_outer"]
    assert held.tolerance["abs"] > 0
    assert f"target at most 0 % (within {held.tolerance['abs']:g} %)" in held.summary()
    exact = next(r for r in load_results().values() if not r.tolerance.get("abs"))
    assert "within" not in exact.summary()
