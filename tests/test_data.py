"""The thesis data: every file loads and validates; malformed files fail with a clear error."""

import shutil

import numpy as np
import pytest

from mbotlib import data
from mbotlib.data import DataError, TableSpec, read_scalars, read_table


@pytest.mark.parametrize("name", sorted(data.TABLES))
def test_every_table_loads_with_source_and_units(name):
    table = data.load_table(name)
    assert table.source.startswith(("Table", "§"))
    assert "p. " in table.source
    assert len(table) == data.TABLES[name].rows
    for column in table.columns:
        if column not in data.TABLES[name].text_columns:
            values = table[column]
            allowed_nan = column in data.TABLES[name].optional_columns
            assert allowed_nan or np.all(np.isfinite(values)), column


def test_table_values_and_si_conversion():
    masses = data.load_table("table_2_2")
    assert masses["mass [g]"][0] == 12.85
    assert masses.si("mass [g]")[0] == pytest.approx(0.01285)
    dh = data.load_table("table_2_1")
    assert dh["alpha_prev [rad]"][1] == pytest.approx(-np.pi / 2)
    assert dh.si("a_prev [mm]")[3] == pytest.approx(0.05)
    assert np.isnan(dh["d [mm]"][4])  # d_5: lost from the thesis text


def test_table_5_1_in_si():
    drive = data.table_5_1()
    assert drive["L_a"] == pytest.approx(15.002e-6)
    assert drive["K_r"] == pytest.approx(214.28)
    assert drive["encoder_resolution"] == pytest.approx(np.deg2rad(0.05))


def test_scalars_load_in_si():
    assert data.scalar("payload_mass").si == pytest.approx(0.030)
    assert data.scalar("sample_period_inner").si == pytest.approx(800e-6)
    np.testing.assert_allclose(data.scalar("ready_pose").si, np.deg2rad([15, 30, 0, 120, 0, 60]))
    assert data.scalar("mdh_d").si[4] == pytest.approx(0.060)
    with pytest.raises(KeyError, match="no scalar"):
        data.scalar("nonexistent")


def _copy(tmp_path, name):
    spec = data.TABLES[name]
    target = tmp_path / spec.file
    shutil.copy(data.data_dir() / "tables" / spec.file, target)
    return target, spec


def _replace(path, old, new):
    path.write_text(path.read_text().replace(old, new, 1))


@pytest.mark.parametrize("old,new,message", [
    ("12.85", "12.x5", r"line 4, column 'mass \[g\]': '12.x5' is not a finite number"),
    ("12.85", "nan", r"line 4, column 'mass \[g\]': 'nan' is not a finite number"),
    ("12.85", "", r"line 4, column 'mass \[g\]': empty cell"),
    ("12.85,0,34.3", "12.85,34.3", r"line 4: expected 5 cells, found 4"),
    ("mass [g]", "mass [kg]", r"header .* does not match"),
    ("# source: Table 2.2, §2.8.1, p. 20\n", "", r"missing '# source:'"),
    ("6,10,10,0,-6\n", "", r"expected 6 data rows, found 5"),
])
def test_malformed_table_names_file_line_and_column(tmp_path, old, new, message):
    path, spec = _copy(tmp_path, "table_2_2")
    _replace(path, old, new)
    with pytest.raises(DataError, match=message) as error:
        read_table(path, spec)
    assert str(path) in str(error.value)


def test_unknown_unit_in_header(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("# source: Table X, p. 1\nlength [furlong]\n1\n")
    with pytest.raises(DataError, match="unknown unit 'furlong'"):
        read_table(path, TableSpec("t.csv", ("length [furlong]",), rows=1))


def test_missing_file():
    with pytest.raises(DataError, match="file not found"):
        read_table(data.data_dir() / "nope.csv", data.TABLES["table_2_2"])


@pytest.mark.parametrize("text,message", [
    ("x: {value: 1, unit: mm}", r"entry 'x': missing field\(s\) \['source'\]"),
    ("x: {value: .nan, unit: mm, source: s}", "must be a finite number"),
    ("x: {value: [1, oops], unit: mm, source: s}", "must be a finite number"),
    ("x: {value: 1, unit: parsec, source: s}", "unknown unit 'parsec'"),
    ("x: {value: 1, unit: mm, source: s, colour: red}", r"unknown field\(s\) \['colour'\]"),
    ("x: [1, 2", "not valid YAML"),
])
def test_malformed_scalars(tmp_path, text, message):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(DataError, match=message) as error:
        read_scalars(path)
    assert str(path) in str(error.value)


def test_equations_as_printed():
    equations = data.load_equations()
    assert sorted(equations) == list(range(1, 103))
    assert "9.204" in equations[87].latex and equations[87].section.startswith("4.1.3")
    assert all(e.latex.strip() for e in equations.values())


def test_data_dir_prefers_the_installed_copy_and_names_what_is_missing(tmp_path, monkeypatch):
    installed = tmp_path / "mbotlib" / "_data"
    shutil.copytree(data.data_dir(), installed)
    clone = tmp_path / "clone" / "data"
    monkeypatch.setattr(data, "_DATA_CANDIDATES", (installed, clone))
    data.data_dir.cache_clear()
    try:
        assert data.data_dir() == installed
        shutil.rmtree(installed)
        data.data_dir.cache_clear()
        with pytest.raises(DataError, match="not installed.*_data.*clone"):
            data.data_dir()
    finally:
        data.data_dir.cache_clear()


def test_scalar_as_printed():
    assert data.scalar("workspace_envelope").printed == "40 × 40 × 30"
    assert data.scalar("baud_rate").printed == "57600"
