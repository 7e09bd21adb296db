#!/usr/bin/env python3
"""Execute the book's notebooks into the execution cache that `jupyter-book build` reads.

    tools/execute_book.py        # `make book` runs it before `jupyter-book build`

The cache (jupyter-cache, ``execute.cache`` of ``_config.yml``) keys each notebook on its code
cells only, so a change in ``mbotlib/``, ``data/`` or the pinned environment would leave
stale outputs in the book.  This script hashes those inputs and, when the hash differs from
the one the cache was filled with, clears the cache and Sphinx's doctrees (which would
otherwise keep the pages of unchanged notebooks).  It then executes the notebooks of
``_toc.yml`` that have no cached execution in parallel, one process per core (jupyter-cache's
``local-parallel`` executor), in the environment the book build gives its kernels; the build
then only reads the cache.

The kernels run on the portable floating-point code paths of ``tools/portability.py`` (numpy's
baseline kernels, OpenBLAS's generic one): the book shows what any x86-64 machine prints, and
the portability check of ``make test`` compares these executions with the committed outputs
instead of running every notebook once more.
"""

from __future__ import annotations

import fnmatch
import hashlib
import logging
import os
import shutil
import sys
from pathlib import Path

import portability
import yaml
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor
from sphinx_external_toc.parsing import parse_toc_yaml

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "_build"
#: What the notebooks' outputs depend on besides their own code (Chapters 5, 6, 8 and Appendix C
#: build and run the firmware).
INPUTS = ("mbotlib", "data", "firmware", "requirements.txt", "pyproject.toml")
#: Files under INPUTS that are built or left behind, not sources (as .gitignore lists them).
GENERATED = ("*/__pycache__/*", "firmware/build/*", "*.eep.bin", "firmware/crash-*",
             "firmware/leak-*", "firmware/timeout-*", "firmware/oom-*")
#: The kernels draw figures inline (the Makefile's MPLBACKEND=Agg would drop them).
INLINE_FIGURES = {"MPLBACKEND": "module://matplotlib_inline.backend_inline"}


def kernel_environment() -> dict[str, str]:
    """What the kernels' environment changes: inline figures, the portable code paths."""
    return {**INLINE_FIGURES, **portability.environment()}


def inputs_hash(kernel_env: dict[str, str]) -> str:
    """SHA-256 over the path and content of every input file, and the kernels' environment."""
    digest = hashlib.sha256(repr(sorted(kernel_env.items())).encode())
    for name in INPUTS:
        path = ROOT / name
        files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
        for file in files:
            name = file.relative_to(ROOT).as_posix()
            if any(fnmatch.fnmatch(name, pattern) for pattern in GENERATED):
                continue
            digest.update(name.encode() + b"\0")
            digest.update(file.read_bytes() + b"\0")
    return digest.hexdigest()


def toc_notebooks() -> list[Path]:
    return [ROOT / f"{doc}.ipynb" for doc in parse_toc_yaml(ROOT / "_toc.yml")
            if (ROOT / f"{doc}.ipynb").is_file()]


def print_times(cache, notebooks: list[str]) -> None:  # noqa: ANN001
    """Execution time of each notebook, slowest first, as the cache recorded it (the report's
    execution table shows the same numbers)."""
    times = []
    for uri in notebooks:
        record = cache.get_cached_project_nb(uri)
        seconds = record.data.get("execution_seconds") if record is not None else None
        times.append((seconds if seconds is not None else -1.0, Path(uri).name))
    for seconds, name in sorted(times, reverse=True):
        shown = f"{seconds:6.1f} s" if seconds >= 0 else "     -  "
        print(f"execute_book: {shown}  {name}")


def main() -> int:
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))["execute"]
    cache_dir = ROOT / config["cache"]
    stamp = cache_dir.with_name(cache_dir.name + ".inputs")
    kernel_env = kernel_environment()
    current = inputs_hash(kernel_env)
    if not stamp.is_file() or stamp.read_text().strip() != current:
        if cache_dir.exists() or (BUILD / ".doctrees").exists():
            print("execute_book: mbotlib/, data/, firmware/ or the environment changed: "
                  "clearing the execution cache and the doctrees")
        shutil.rmtree(cache_dir, ignore_errors=True)
        shutil.rmtree(BUILD / ".doctrees", ignore_errors=True)
    cache_dir.parent.mkdir(parents=True, exist_ok=True)
    stamp.write_text(current + "\n")

    # The environment of the book build's kernels: the book's Sphinx extension
    # (book/_ext/meshcat_viewer.py) sets the same variable in the Sphinx process.
    from mbotlib.presentation import static_scene

    os.environ.update(kernel_env)
    os.environ[static_scene.BOOK_ENV] = static_scene.BOOK_VIEWER_JS

    cache = get_cache(cache_dir)
    notebooks = [str(p) for p in toc_notebooks()]
    for path in notebooks:
        cache.add_nb_to_project(path)
    logging.basicConfig(level=logging.INFO, format="execute_book: %(message)s")
    executor = load_executor("local-parallel", cache, logger=logging.getLogger("execute_book"))
    result = executor.run_and_cache(filter_uris=notebooks, timeout=int(config["timeout"]),
                                    allow_errors=bool(config["allow_errors"]))
    failed = result.excepted + result.errored
    for uri in failed:
        record = cache.get_project_record(uri)
        print(f"execute_book: {uri} failed\n{record.traceback or ''}", file=sys.stderr)
    print_times(cache, notebooks)
    print(f"execute_book: {len(result.succeeded)} executed, {len(failed)} failed, "
          f"{len(notebooks) - len(result.succeeded) - len(failed)} from the cache")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
