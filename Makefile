# mbot-book: the two commands are `make book` and `make test`.
# Each sets up what it needs on a fresh Debian/Ubuntu machine: the Debian packages
# for the firmware toolchain and simulator, and a virtual environment from requirements.txt.

SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1

DEBIAN_PACKAGES := gcc-avr avr-libc arduino-core-avr simavr libsimavr-dev \
                   g++ make clang libclang-rt-14-dev python3-venv \
                   chromium fonts-noto-color-emoji

.PHONY: book test lint debs venv clean ledger notebooks bench firmware pdf

# The notebooks run in parallel into the execution cache (cleared when mbotlib/, data/ or the
# environment change), on the portable code paths of tools/portability.py, then the build reads
# it; its kernels draw figures inline, not Agg.
book: venv
	$(PY) tools/execute_book.py
	MPLBACKEND=module://matplotlib_inline.backend_inline $(VENV)/bin/jupyter-book build . -W --keep-going
	@echo "HTML written to _build/html/index.html"

# The whole book as one PDF, offline: the single-page build printed by Debian's Chromium
# (Jupyter Book's pdfhtml builder would download a browser).
pdf: venv
	$(PY) tools/execute_book.py
	MPLBACKEND=module://matplotlib_inline.backend_inline $(VENV)/bin/jupyter-book build . --builder singlehtml -W --keep-going
	$(PY) tools/print_pdf.py _build/singlehtml _build/pdf/mbot-book.pdf

# Every step of the CI; each prints its name and time, and a failure names the step and the
# command that reruns it (tools/step.sh).  The notebooks run twice: under nbval as they are,
# then for the book on numpy's baseline kernels and OpenBLAS's generic one, where nbval's
# comparison checks those executions (tools/portability.py): the checked outputs must be the
# same on any x86-64 machine.  The book step then builds from the execution cache.
# Independent steps run side by side on the two cores (tools/together.sh): the environment and
# lint beside the firmware, the unit tests, benchmarks and nbval beside the book's.
NBVAL := $(PY) -m pytest -n 2 --dist loadfile --nbval-lax --nbval-current-env -p no:randomly
STEP := @tools/step.sh
TEST_START := $(shell date +%s)

test:
	$(STEP) 1/10 "Debian packages" "make debs" $(MAKE) --no-print-directory debs
	@tools/together.sh \
	    'tools/step.sh 2/10 "virtual environment ($(VENV) from requirements.txt)" "make venv" \
	        $(MAKE) --no-print-directory venv && \
	     tools/step.sh 3/10 "lint: ruff and mypy" "make lint" $(MAKE) --no-print-directory lint' \
	    'tools/step.sh 4/10 "firmware: host tests, fuzzer, simulator harness" \
	        "make -C firmware -j2 -O test" $(MAKE) -C firmware -j2 -O test'
	@tools/together.sh \
	    'tools/step.sh 5/10 "unit tests" "$(PY) -m pytest -n 2 tests" $(PY) -m pytest -n 2 tests && \
	     tools/step.sh 6/10 "benchmarks, quick" "$(PY) benchmarks/run.py --quick" \
	        $(PY) benchmarks/run.py --quick && \
	     tools/step.sh 7/10 "notebooks under nbval" "$(NBVAL) notebooks" $(NBVAL) notebooks' \
	    'tools/step.sh 8/10 "portability: the book executed on the portable code paths, checked" \
	        "$(PY) tools/portability.py" $(PY) tools/portability.py && \
	     tools/step.sh 9/10 "book: build the HTML from the execution cache" "make book" \
	        $(MAKE) --no-print-directory book'
	$(STEP) 10/10 "browser: every page in headless Chromium" "$(PY) -m pytest -n 2 tests/browser" \
	    $(PY) -m pytest -n 2 tests/browser
	@echo "make test: all 10 steps passed in $$(( $$(date +%s) - $(TEST_START) )) s"

# ruff on the code and the notebooks, mypy on the package, tools and tests (pyproject.toml).
lint: venv
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy

venv: debs $(STAMP)

# Install the Debian packages that are missing (root, or through sudo).
debs:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	    echo "Installing Debian packages:" $$missing; \
	    SUDO=$$([ "$$(id -u)" = 0 ] || echo sudo); \
	    $$SUDO apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(STAMP): requirements.txt pyproject.toml
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install --progress-bar off -r requirements.txt
	$(VENV)/bin/pip install -q --no-deps --no-build-isolation -e .
	touch $@

# Re-execute notebooks in place (keeps only the outputs nbval compares).
notebooks: venv
	$(PY) tools/notebook.py execute notebooks/*.ipynb

# Re-record the `ours` values of the reproduction ledger from the code.
ledger: venv
	MBOT_RECORD_CLAIMS=1 $(PY) tools/notebook.py execute notebooks/*.ipynb
	$(PY) -m mbotlib.claims

bench: venv
	$(PY) benchmarks/run.py
	$(PY) benchmarks/firmware_tick.py

# The ATmega328P firmware (flash/RAM use printed) and its simavr harness.
firmware: debs
	$(MAKE) -C firmware all sim

clean:
	rm -rf _build
	$(MAKE) -C firmware clean
