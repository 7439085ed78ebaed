# stiffkit: the two commands of the README are `make book` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
STAMP  := $(VENV)/.installed
ASSETS := web-assets/.versions
NODE_CHECK := tools/browser/node_modules/playwright-core/package.json
NBVAL  := --nbval-lax --nbval-current-env --nbval-sanitize-with .nbval-sanitize.cfg --nbval-cell-timeout=300

# Python may write its bytecode caches (__pycache__/, ignored by git): some machines set PYTHONDONTWRITEBYTECODE=1,
# and uv installs without .pyc files, so every process then compiles sympy, matplotlib, scipy, ... from source
# again (measured: `import sympy` 2.8 s instead of 0.5 s, pyplot 1.7 s instead of 0.65 s; every kernel pays it)
unexport PYTHONDONTWRITEBYTECODE

.PHONY: venv warm assets browser-deps book test unit unit-pure unit-kernel nbval browser-check benchmarks clean kernel lab lab-check install-check wheel-check

venv: $(STAMP)

# uv installs the pinned requirements (same versions as pip would: every one is pinned) in about a tenth of
# pip's time; the package itself and the wheel check use plain pip, as a user would (CONTRIBUTING.md)
UV_VERSION := 0.13.15
$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)
	$(BIN)/uv pip install --quiet --python $(PY) -r requirements.txt
	$(BIN)/pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 >/dev/null
	$(MAKE) --no-print-directory kernel
	touch $@

# numba's on-disk cache of the 3-PUU kernels, compiled once (20-40 s), so that a chapter's first run does not
# wait; `make book` and `make lab` need it, make test warms it at the start of its second lane
WARM := $(VENV)/.numba-warm
warm: $(WARM)
$(WARM): $(STAMP) stiffkit/puu/kernels.py stiffkit/puu/design_kernel.py
	$(PY) tools/lab/warm_numba.py
	touch $@

# the kernel a student's own JupyterLab or VS Code offers: "Python (stiffkit)", user-level
kernel:
	$(PY) -m ipykernel install --user --name stiffkit --display-name "Python (stiffkit)" >/dev/null
	@echo "kernel: Python (stiffkit) -> $(CURDIR)/$(PY)"

# the classroom: JupyterLab on notebooks/ (loopback, token; prints the URL)
lab: venv assets kernel warm
	$(PY) tools/lab/warm_numba.py
	tools/lab/lab.sh

assets: $(ASSETS)

$(ASSETS): tools/fetch_web_assets.sh
	tools/fetch_web_assets.sh

# headless Chromium from Debian, driven by playwright-core (never its own browser download)
browser-deps: $(NODE_CHECK)
	@command -v chromium >/dev/null || { \
	  echo "installing Debian's chromium"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; }

$(NODE_CHECK): tools/browser/package.json tools/browser/package-lock.json
	cd tools/browser && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --silent
	touch $@

book: venv assets warm
	tools/build_book.sh
	tools/lab/after_book.sh
	@echo "The book: $(CURDIR)/_build/html/index.html"

unit: venv
	$(PY) -m pytest tests --doctest-modules stiffkit -q

# the two halves of `make unit` that make test runs apart: kernel-free (beside the notebook runs) and the
# tests that start kernels (tests/conftest.py: KERNEL_FILES; under the notebook lock)
unit-pure: venv
	STIFFKIT_NO_KERNELS=1 $(PY) -m pytest tests --doctest-modules stiffkit -q -m "not kernel" --durations=15

unit-kernel: venv
	$(PY) -m pytest tests -q -m kernel --durations=15

# panels live under nbval (one frame each): the precomputed players are built and checked by the book
# build, the browser check and tests/test_player.py. make test runs it as
# `make nbval NBVAL_PANELS=player NBVAL_RECORD=_build/executed/notebooks`: the chapters' players are built
# and each executed chapter is recorded for the book (tools/nbval_record.py), so a chapter runs once for both
NBVAL_PANELS ?= live
NBVAL_RECORD ?=
nbval: venv
	STIFFKIT_PANELS=$(NBVAL_PANELS) PYTHONPATH=tools $(PY) -m pytest $(NBVAL) \
	  $(if $(NBVAL_RECORD),-p nbval_record --record-executed $(NBVAL_RECORD)) notebooks -q

# every page of the built book in headless Chromium, with a full-page screenshot of each in
# _build/screenshots/ (to look at); make test runs it with BROWSER_SHOTS=no (the same rules, no screenshots)
BROWSER_SHOTS ?= yes
BROWSER_ARGS ?=
browser-check: browser-deps
	node tools/browser/check.mjs _build/html _build/screenshots $(if $(filter no,$(BROWSER_SHOTS)),--no-screenshots) $(BROWSER_ARGS)

# the classroom in a real browser: JupyterLab from the venv, every chapter Run All, sliders, no raw MyST
# (under the notebook lock, as tools/build_book.sh; STIFFKIT_NB_LOCK=none when the caller holds it)
LAB_LOCK = $(if $(filter none,$(STIFFKIT_NB_LOCK)),,flock $(or $(STIFFKIT_NB_LOCK),/tmp/stiffkit-nb.lock))
lab-check: venv browser-deps kernel
	$(LAB_LOCK) node tools/lab/classroom_test.mjs

# a student who only has the book: the chapters' install command in a clean venv, from the built site
# (after make book; about 3-4 min, most of it pip installing into the clean venv: not part of make test)
install-check:
	tools/lab/install_check.sh _build/html

# an engineer's install: the wheel of this checkout, plain `pip install` into a fresh venv (no requirements
# file), then `stiffkit --version` and `stiffkit report` on every file in examples/ (tests/test_wheel.py)
wheel-check: venv
	STIFFKIT_WHEEL_CHECK=1 $(PY) -m pytest tests/test_wheel.py -q -s

# everything: unit tests, nbval, the book, the browser check, the classroom test, the wheel check, in two
# lanes (kernels one at a time under the notebook lock; the rest beside them): tools/test_all.sh
test: venv assets browser-deps kernel
	tools/test_all.sh

benchmarks: venv
	for b in benchmarks/*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

clean:
	rm -rf _build
