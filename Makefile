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

.PHONY: book test lint debs venv clean ledger notebooks bench firmware

# The notebooks run in parallel into the execution cache (cleared when mbotlib/, data/ or the
# environment change), then the build reads it; its kernels draw figures inline, not Agg.
book: venv
	$(PY) tools/execute_book.py
	MPLBACKEND=module://matplotlib_inline.backend_inline $(VENV)/bin/jupyter-book build . -W --keep-going
	@echo "HTML written to _build/html/index.html"

# Lint, unit tests, every notebook under nbval, then the built book in headless Chromium.
test: venv
	$(MAKE) --no-print-directory lint
	$(MAKE) -C firmware test
	$(PY) -m pytest -n 2 tests
	$(PY) benchmarks/run.py --quick
	$(PY) -m pytest -n 2 --dist loadfile --nbval-lax --nbval-current-env -p no:randomly notebooks
	$(MAKE) --no-print-directory book
	$(PY) -m pytest tests/browser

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
	$(VENV)/bin/pip install -q -r requirements.txt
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
