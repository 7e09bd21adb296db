"""Sphinx extension: serve the meshcat viewer script with the book, at
``mbotlib.presentation.static_scene.BOOK_VIEWER_JS``.

It sets ``BOOK_ENV`` before the notebooks execute, so that ``viz.show_in_book`` references
the served copy instead of inlining the script into every scene, and copies the script (and its
licence notice) into the HTML output when the build finishes.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from mbotlib.presentation.static_scene import BOOK_ENV, BOOK_VIEWER_JS, copy_viewer_js


def _copy_viewer_js(app: Any, exception: Exception | None) -> None:
    if exception is None and app.builder.format == "html":
        copy_viewer_js(Path(app.outdir))


def setup(app: Any) -> dict[str, Any]:
    os.environ[BOOK_ENV] = BOOK_VIEWER_JS
    app.connect("build-finished", _copy_viewer_js)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
