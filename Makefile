# gearmodel: one command builds the book, one runs the tests (both set up the venv).
#   make book        venv + jupytext -> papermill -> jupyter-book build (HTML in _build/html)
#   make book QUICK=1   the same at reduced resolution, into _build/quick (book/ untouched)
#   make book FORCE=1   execute every chapter even when its executed notebook is up to date
#   make book JOBS=1    one chapter at a time (default: two at once on two cores or more)
#   make test        venv + architecture contracts (lint-imports) + the kernels compiled
#                    once (tools/warm_kernels.py) + nbval on book/*.ipynb + the unit tests
#                    not marked slow (JOBS workers) + the browser tests: CI's command
#   make slow        the tests marked slow (bitwise recomputes of the search and the
#                    stability study, chapter reruns, convergence orders), not in CI
#   make lint        the architecture contracts only (pyproject.toml [tool.importlinter])
#   make browser     build the HTML (no execution), then tests/browser in headless Chromium
#   make bench       the speed benchmark (bench/run.py)
#   make search      the search over the paper's readings -> its package data (about 1 h)
#   make stability   every claim under the numerical settings -> its package data
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export GEARMODEL_CACHE ?= $(CURDIR)/.cache/gearmodel
export NUMBA_CACHE_DIR ?= $(CURDIR)/.cache/numba
export TQDM_DISABLE = 1
export PYDEVD_DISABLE_FILE_VALIDATION = 1

NOTEBOOKS := $(sort $(wildcard notebooks/*.py))
QUICK ?=
# chapters executed at once by make book and make nbval (the machine's cores, at most 2)
JOBS ?= $(shell n=$$(nproc 2>/dev/null || echo 1); [ $$n -ge 2 ] && echo 2 || echo 1)
# nbval's order: the chapters that cost most first, as make book runs them (BUILD_FIRST in
# gearmodel.paper.chapters), so that two workers finish together; the root page
# (book/intro.ipynb, whose findings read the other chapters' results) last
NB_ORDER = $(shell $(PY) tools/build_book.py --print-order)

.PHONY: venv lint warm test unit slow nbval browser book bench search stability clean clean-cache

venv: $(STAMP)
$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 > /dev/null
	touch $(STAMP)

# the package's layers and private modules (contracts in pyproject.toml)
lint: venv
	$(VENV)/bin/lint-imports

# the unit tests on JOBS workers (pytest-xdist): the tests are independent, and the
# results cache and numba's disk cache, shared by the workers, take concurrent writers;
# the package's kernels are compiled first, once, JOBS processes at once
# (tools/warm_kernels.py: otherwise each worker compiled them all)
warm: venv
	$(PY) tools/warm_kernels.py --jobs $(JOBS)

# CI's unit tests leave out those marked slow (make slow runs them): CI stays within its
# ten minutes; the ten slowest tests of the run are listed at its end
unit: warm
	$(PY) -m pytest -q tests --ignore=tests/browser -m "not slow" --durations=10 \
	    $(if $(filter-out 1,$(JOBS)),-n $(JOBS),)

slow: warm
	$(PY) -m pytest -q tests --ignore=tests/browser -m slow --durations=10 \
	    $(if $(filter-out 1,$(JOBS)),-n $(JOBS),)

# one notebook per worker (--dist loadscope keeps a notebook's cells in order, in one
# kernel), handed out in NB_ORDER: without --no-loadscope-reorder pytest-xdist (>= 3.5)
# hands out the notebooks with the most cells first, and the two costliest came last
nbval: warm
	$(PY) -m pytest -q -p no:cacheprovider --nbval-lax --nbval-current-env \
	    --nbval-cell-timeout=3000 \
	    $(if $(filter-out 1,$(JOBS)),-n $(JOBS) --dist loadscope --no-loadscope-reorder,) \
	    $(NB_ORDER)

# the HTML is built from the committed book/*.ipynb with warnings as errors (-W); Chromium
# is Debian's (CI runs as root); Playwright never downloads a browser
browser: venv
	$(PY) tools/build_book.py --no-execute
	command -v chromium > /dev/null || apt-get install -y chromium \
	    || (apt-get update && apt-get install -y chromium)
	$(PY) -m pytest -q tests/browser

# nbval first: the unit tests then read the book's results from the results cache
test: lint nbval unit browser

book: venv
	$(PY) tools/build_book.py $(if $(QUICK),--quick,) $(if $(FORCE),--force,) --jobs $(JOBS)

bench: venv
	$(PY) bench/run.py

# the search over the paper's readings (chapter 11): 1024 readings under the book's rules
# V2 (each axis a located fold or profiled), resumable from the results cache; rewrites
# the package data gearmodel/paper/readings/data/search.npz (and search.png beside it)
search: venv
	$(VENV)/bin/gearmodel search --n 1024 --n-full 256 --rules V2 -o gearmodel/paper/readings/data/search.npz

# each verdict's stability over the numerical settings (chapter 7, the scorecard):
# resumable from the results cache; rewrites gearmodel/paper/stability/data/stability.npz
stability: venv
	$(VENV)/bin/gearmodel stability -o gearmodel/paper/stability/data/stability.npz

clean:
	rm -rf _build

clean-cache:
	$(PY) -m gearmodel cache clear
