"""tools/notebook.py: jupytext's percent format both ways, cell metadata and ids kept."""

import importlib.util
import sys
from pathlib import Path

import nbformat
import pytest

TOOL = Path(__file__).resolve().parent.parent / "tools" / "notebook.py"


@pytest.fixture(scope="module")
def tool():
    spec = importlib.util.spec_from_file_location("notebook_tool", TOOL)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def _notebook():
    caption = {"figure": {"caption": "Figure 2.3: Frames", "name": "fig-2-3"}}
    cells = [nbformat.v4.new_markdown_cell("# Title\n\nText with `code`.\n\n$$x^2$$"),
             nbformat.v4.new_code_cell("import numpy as np\n\n\nprint(np.pi)",
                                       metadata={"mystnb": caption}),
             nbformat.v4.new_code_cell("print(1)",
                                       metadata={"tags": ["hide-input", "nbval-check-output"],
                                                 "execution": {"iopub": "x"}})]
    notebook = nbformat.v4.new_notebook(cells=cells)
    notebook.cells[2].outputs = [nbformat.v4.new_output("stream", text="1\n")]
    return notebook


def test_round_trip_keeps_cells_metadata_and_ids(tool, tmp_path):
    original = _notebook()
    nbformat.write(original, tmp_path / "a.ipynb")
    tool.to_script(tmp_path / "a.ipynb", tmp_path / "a.py")
    script = (tmp_path / "a.py").read_text()
    assert script.startswith("# %% [markdown]\n# # Title")       # no notebook header
    assert '# %% mystnb={"figure"' in script
    assert 'tags=["hide-input", "nbval-check-output"]' in script
    assert "execution" not in script
    tool.from_script(tmp_path / "a.py", tmp_path / "a.ipynb")
    back = nbformat.read(tmp_path / "a.ipynb", as_version=4)
    nbformat.validate(back)
    assert [(c.cell_type, c.source, c.id) for c in back.cells] == [
        (c.cell_type, c.source, c.id) for c in original.cells]
    assert back.cells[1].metadata == {"mystnb": original.cells[1].metadata["mystnb"]}
    assert back.cells[2].metadata == {"tags": ["hide-input", "nbval-check-output"]}
    assert back.cells[2].outputs == []                              # `execute` fills them
    assert set(back.metadata) == {"kernelspec", "language_info"}


def test_from_script_gives_changed_cells_new_ids(tool, tmp_path):
    nbformat.write(_notebook(), tmp_path / "a.ipynb")
    tool.to_script(tmp_path / "a.ipynb", tmp_path / "a.py")
    text = (tmp_path / "a.py").read_text().replace("print(1)", "print(2)")
    (tmp_path / "a.py").write_text(text)
    before = [c.id for c in nbformat.read(tmp_path / "a.ipynb", as_version=4).cells]
    tool.from_script(tmp_path / "a.py", tmp_path / "a.ipynb")
    after = [c.id for c in nbformat.read(tmp_path / "a.ipynb", as_version=4).cells]
    assert after[:2] == before[:2] and after[2] != before[2]
