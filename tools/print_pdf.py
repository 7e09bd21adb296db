#!/usr/bin/env python3
"""Print the single-page build of the book to a PDF with Debian's Chromium, offline.

    tools/print_pdf.py [_build/singlehtml] [_build/pdf/mbot-book.pdf]   # `make pdf` runs it

Jupyter Book's ``pdfhtml`` builder downloads a browser when it runs; this uses the Chromium
that the browser test drives (``/usr/bin/chromium``, through Playwright), serves the pages on
localhost, blocks every other address, waits for MathJax to typeset every formula and for the
figures to load, then prints A4 with the print stylesheet of ``book/_static/mbot-book.css``
(code and outputs wrap instead of being cut at the margin).
"""

from __future__ import annotations

import functools
import shutil
import sys
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

from playwright.sync_api import Route, sync_playwright

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = "/usr/bin/chromium"
TIMEOUT_MS = 300_000


def main(argv: list[str]) -> int:
    site = Path(argv[0]) if argv else ROOT / "_build" / "singlehtml"
    out = Path(argv[1]) if len(argv) > 1 else ROOT / "_build" / "pdf" / "mbot-book.pdf"
    pages = sorted(site.glob("**/*.html"), key=lambda p: p.stat().st_size)
    if not pages or pages[-1].stat().st_size < 100_000:
        print(f"{site} has no single-page build: run "
              "`jupyter-book build . --builder singlehtml` first", file=sys.stderr)
        return 1
    # The page (book/intro.html) links its images and scripts as if it were at the top of the
    # build, where the index is only a redirect to it: print a copy from there.
    index = site / "mbot-book.html"
    shutil.copyfile(pages[-1], index)

    class Quiet(SimpleHTTPRequestHandler):
        def log_message(self, *args: object) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    origin = f"http://127.0.0.1:{server.server_address[1]}"

    def local_only(route: Route) -> None:
        if route.request.url.startswith((origin + "/", "data:")):
            route.continue_()
        else:
            route.abort()

    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True,
                                        args=["--no-sandbox", "--disable-gpu"])
            page = browser.new_page()
            page.set_default_timeout(TIMEOUT_MS)
            page.route("**/*", local_only)
            page.goto(f"{origin}/{index.relative_to(site).as_posix()}", wait_until="load")
            # evaluate() awaits the promise: every formula is typeset when it returns.
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            page.wait_for_function("() => [...document.images].every(i => i.complete)")
            page.emulate_media(media="print")
            out.parent.mkdir(parents=True, exist_ok=True)
            page.pdf(path=str(out), format="A4", print_background=True,
                     margin={"top": "15mm", "bottom": "15mm", "left": "12mm", "right": "12mm"})
            browser.close()
    finally:
        server.shutdown()
        server.server_close()
    print(f"PDF written to {out} ({out.stat().st_size / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
