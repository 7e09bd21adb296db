"""The built book in a browser: every page of ``_build/html``, served on localhost and opened in
headless Chromium (Debian's ``/usr/bin/chromium``, driven by Playwright; no browser download).

For every page: no console errors or uncaught exceptions; no request leaves localhost (each
one is blocked and reported); every local link, image, script and stylesheet resolves, with
its ``#fragment``; every image has loaded; MathJax has typeset every formula and no raw
``$$`` is left; each figure the notebook draws (a cell with ``plt.show()``) has an image, and
each 3-D scene (``viz.show_in_book``) a meshcat viewer with its canvas.  A screenshot of each
page goes to ``_build/screenshots/``.

Run after ``make book`` (``make test`` does both): ``pytest tests/browser``.
"""

from __future__ import annotations

import functools
import re
import threading
from collections.abc import Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

import nbformat
import pytest
from playwright.sync_api import (
    BrowserContext,
    ConsoleMessage,
    Error,
    Page,
    Response,
    Route,
    sync_playwright,
)
from sphinx_external_toc.parsing import parse_toc_yaml

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = "/usr/bin/chromium"
# --user-data-dir is given by launch_persistent_context (a fresh directory per session).
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
#: The tallest screenshot, in CSS pixels: a long notebook is cut there.
SCREENSHOT_HEIGHT = 10000
TIMEOUT_MS = 60_000  # generous: a loaded 2-core CI machine renders the 3-D pages slowly

#: Every page of the toc, and the two that Sphinx adds.
PAGES = [*parse_toc_yaml(ROOT / "_toc.yml"), "genindex", "search"]

# Collected in the page: the URL of every link and resource, whether images have loaded,
# whether MathJax typeset every formula, and any raw TeX left in the prose.
_COLLECT = """async () => {
  const urls = (selector, attr) =>
    [...document.querySelectorAll(selector)].map(e => e[attr]).filter(u => u);
  const maths = [...document.querySelectorAll('.math')];
  let mathjax = null;
  if (maths.length) {
    mathjax = window.MathJax && window.MathJax.startup ? 'loaded' : 'missing';
    if (mathjax === 'loaded') await window.MathJax.startup.promise;
  }
  const prose = (document.querySelector('main') || document.body).cloneNode(true);
  prose.querySelectorAll('pre, code, script, style, mjx-container, .highlight')
       .forEach(e => e.remove());
  return {
    links: urls('a[href]', 'href'),
    resources: [...urls('img[src], script[src], iframe[src], source[src], embed[src]', 'src'),
                ...urls('link[href]', 'href')],
    broken_images: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0))
                                       .map(i => i.src),
    mathjax: mathjax,
    untypeset: maths.filter(m => !m.querySelector('mjx-container')).map(m => m.textContent),
    math_errors: [...document.querySelectorAll('mjx-merror')].map(e => e.textContent),
    raw_tex: (prose.textContent.match(/.{0,40}(\\$\\$|\\\\begin\\{).{0,40}/g) || []),
    cells: [...document.querySelectorAll('div.cell')].map(c => ({
      images: c.querySelectorAll('.cell_output img').length,
      scenes: c.querySelectorAll('.cell_output iframe.mbot-meshcat').length})),
  };
}"""


def _source(docname: str) -> Path | None:
    matches = [p for p in ROOT.glob(f"{docname}.*") if p.suffix in (".ipynb", ".md")]
    return matches[0] if matches else None


def expected_outputs(docname: str) -> list[dict[str, int]] | None:
    """What each rendered code cell of a notebook must show: an image for ``plt.show()``, a 3-D
    scene for ``show_in_book``; ``None`` for a page that is not a notebook."""
    source = _source(docname)
    if source is None or source.suffix != ".ipynb":
        return None
    out = []
    for cell in nbformat.read(source, as_version=4).cells:
        tags = set(cell.metadata.get("tags", []))
        if cell.cell_type != "code" or "remove-cell" in tags:
            continue
        shown = "remove-output" not in tags
        out.append({"images": int(shown and "plt.show()" in cell.source),
                    "scenes": int(shown and "show_in_book(" in cell.source)})
    return out


@functools.cache
def _ids(path: Path) -> frozenset[str]:
    return frozenset(re.findall(r'\sid="([^"]+)"', path.read_text(encoding="utf-8")))


def _local_target(url: str, origin: str) -> tuple[Path, str] | None:
    """The file (and fragment) a same-origin URL names; ``None`` for any other URL."""
    parts = urlsplit(url)
    if f"{parts.scheme}://{parts.netloc}" != origin:
        return None
    path = HTML / unquote(parts.path).lstrip("/")
    return (path / "index.html" if parts.path.endswith("/") else path), parts.fragment


def link_problems(links: list[str], resources: list[str], origin: str) -> list[str]:
    out = []
    for url in dict.fromkeys(links + resources):
        scheme = urlsplit(url).scheme
        if scheme in ("mailto", "javascript", "data", "about", "blob"):
            continue
        target = _local_target(url, origin)
        if target is None:
            if url in resources:
                out.append(f"external resource {url}")
            continue  # a link to another site: fine, it is not loaded
        path, fragment = target
        if not path.is_file():
            out.append(f"broken link {url}")
        elif fragment and path.suffix == ".html" and unquote(fragment) not in _ids(path):
            out.append(f"broken anchor {url}")
    return out


@pytest.fixture(scope="session")
def origin() -> Iterator[str]:
    """``_build/html`` served on 127.0.0.1."""
    if not (HTML / "index.html").is_file():
        pytest.fail(f"{HTML} has no built book: run `make book` first")

    class Quiet(SimpleHTTPRequestHandler):
        def log_message(self, *args: object) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0),
                                 functools.partial(Quiet, directory=str(HTML)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[BrowserContext]:
    """Headless Chromium with a fresh profile (``--user-data-dir``)."""
    if not Path(CHROMIUM).is_file():
        pytest.fail(f"{CHROMIUM} is missing: `make debs` installs Debian's chromium")
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=CHROMIUM,
            headless=True, args=FLAGS, viewport={"width": 1280, "height": 900})
        context.set_default_timeout(TIMEOUT_MS)
        yield context
        context.close()


def test_every_toc_page_is_built() -> None:
    missing = [d for d in PAGES if not (HTML / f"{d}.html").is_file()]
    assert not missing, f"pages of _toc.yml not in {HTML}: {missing}"


def test_no_page_references_an_external_resource() -> None:
    """Statically, over every HTML file: no script, stylesheet, image or frame from another
    site (the browser test below sees only what a page loads)."""
    pattern = re.compile(r'<(?:script|link|img|iframe|source|embed)\b[^>]*?\s(?:src|href)='
                         r'"((?:https?:)?//[^"]*)"', re.IGNORECASE)
    found = {str(p.relative_to(HTML)): pattern.findall(p.read_text(encoding="utf-8"))
             for p in HTML.rglob("*.html") if "_static" not in p.parts}
    assert not {k: v for k, v in found.items() if v}


def watch(page: Page, origin: str, problems: list[str]) -> None:
    """Report into ``problems`` every console error, uncaught exception, failed or refused
    request, and block every request that leaves ``origin``."""

    def route(request: Route) -> None:
        url = request.request.url
        if url.startswith((origin + "/", "data:")):
            request.continue_()
        else:
            problems.append(f"external request {url}")
            request.abort()

    def console(message: ConsoleMessage) -> None:
        if message.type == "error":
            problems.append(f"console: {message.text}")

    def response(reply: Response) -> None:
        if reply.status >= 400:
            problems.append(f"{reply.status}: {reply.url}")

    page.route("**/*", route)
    page.on("console", console)
    page.on("response", response)
    page.on("pageerror", lambda error: problems.append(f"uncaught: {error}"))
    page.on("requestfailed", lambda request: problems.append(
        f"failed: {request.url} {request.failure}"))


def content_problems(docname: str, found: dict, origin: str) -> list[str]:
    """What is wrong with the links, images, math and outputs that ``_COLLECT`` found."""
    out = link_problems(found["links"], found["resources"], origin)
    out += [f"image not loaded: {src}" for src in found["broken_images"]]
    if found["mathjax"] == "missing":
        out.append("the page has math but MathJax did not load")
    out += [f"not typeset: {tex[:80]}" for tex in found["untypeset"]]
    out += [f"MathJax error: {text}" for text in found["math_errors"]]
    out += [f"raw TeX in the text: {text!r}" for text in found["raw_tex"]]
    expected = expected_outputs(docname)
    if expected is not None:
        if len(expected) != len(found["cells"]):
            out.append(f"{len(expected)} code cells in the notebook, "
                       f"{len(found['cells'])} on the page")
        for i, (want, got) in enumerate(zip(expected, found["cells"], strict=False), start=1):
            out += [f"code cell {i}: no {kind[:-1]} in its output"
                    for kind in ("images", "scenes") if got[kind] < want[kind]]
    return out


@pytest.mark.parametrize("docname", PAGES)
def test_page(docname: str, origin: str, browser: BrowserContext) -> None:
    assert (HTML / f"{docname}.html").is_file(), f"{docname} is in _toc.yml but not built"
    problems: list[str] = []
    page = browser.new_page()
    watch(page, origin, problems)
    try:
        page.goto(f"{origin}/{docname}.html", wait_until="load")
        for frame in page.locator("iframe.mbot-meshcat").element_handles():
            try:
                content = frame.content_frame()
                assert content is not None, "a meshcat iframe without a document"
                content.wait_for_function(
                    "() => window.viewer !== undefined && document.querySelector('canvas')")
            except Error as error:
                problems.append(f"meshcat viewer without canvas: {error.message.splitlines()[0]}")
        found = page.evaluate(_COLLECT)
        page.wait_for_load_state("networkidle")
        height = min(page.evaluate("document.documentElement.scrollHeight"), SCREENSHOT_HEIGHT)
        page.screenshot(path=SCREENSHOTS / f"{docname.replace('/', '__')}.png", full_page=True,
                        clip={"x": 0, "y": 0, "width": 1280, "height": height})
    finally:
        page.close()
    problems += content_problems(docname, found, origin)
    assert not problems, f"{docname}:\n  " + "\n  ".join(problems)
