# rotorlab: one-command set-up, tests and book build on a machine with Python 3.11 and make.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# Compiled numba kernels are cached inside the project (ignored by git), so the
# compile time is paid once per machine. Numba checks only the timestamp of the file that
# defines a kernel, not of the files whose kernels it calls (newmark_fast calls bearing's), so
# the directory is named after a hash of rotorlab's top-level sources: any edit compiles afresh.
KERNEL_SOURCES := $(shell cat rotorlab/*.py | sha256sum | cut -c1-16)
export NUMBA_CACHE_DIR := $(CURDIR)/.numba_cache/$(KERNEL_SOURCES)
# rotorlab's sweep cache, shared by the tests, the book and live sessions.
export ROTORLAB_CACHE_DIR ?= $(CURDIR)/.rotorlab_cache
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: all setup test book verify verify-data lab bench clean browser-test book-student student-config identify

all: test book

$(STAMP): environment.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

setup: $(STAMP)

## make test: the unit tests and nbval on every notebook of the book
test: $(STAMP)
	MPLBACKEND=Agg $(PY) -m pytest tests book --nbval-lax -p no:cacheprovider --durations=40

## make book: build the HTML book into _build/html, failing on any warning. Every notebook is
## executed afresh, BOOK_JOBS at a time (scripts/execute_book.py, into a new jupyter-cache in
## _build/.jupyter_cache); jupyter-book then builds from _build/_config_book.yml, which is _config.yml
## with execute_notebooks: cache, so it takes those outputs instead of running each notebook again.
BOOK_JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BOOK_CONFIG := _build/_config_book.yml
JUPYTER_CACHE := $(CURDIR)/_build/.jupyter_cache

book: $(STAMP)
	$(PY) scripts/book_config.py $(BOOK_CONFIG) --execute cache --cache $(JUPYTER_CACHE)
	$(PY) scripts/execute_book.py --jobs $(BOOK_JOBS) --cache $(JUPYTER_CACHE)
	$(VENV)/bin/jupyter-book build . --config $(BOOK_CONFIG) --all -W -n --keep-going

## make book-student: the student edition, the book without the solutions (sphinx-exercise's
## hide_solutions), into _build/student (its HTML in _build/student/_build/html). Its config,
## _build/_config_student.yml, is _config.yml plus hide_solutions and the main build's jupyter-cache;
## STUDENT_EXECUTE=cache reuses the outputs of a cached build (`make book-student STUDENT_EXECUTE=cache`).
STUDENT_CONFIG ?= _build/_config_student.yml
STUDENT_EXECUTE ?=

student-config:
	$(PY) scripts/book_config.py $(STUDENT_CONFIG) --hide-solutions --cache $(JUPYTER_CACHE) \
	  $(if $(STUDENT_EXECUTE),--execute $(STUDENT_EXECUTE))

book-student: $(STAMP) student-config
	$(VENV)/bin/jupyter-book build . --config $(STUDENT_CONFIG) --path-output _build/student -W -n --keep-going

## make verify: rotorlab against ROSS 2.3.0, in its own pinned environment (.venv-verify)
VVENV := .venv-verify
VPY := $(VVENV)/bin/python
VSTAMP := $(VVENV)/.installed

$(VSTAMP): verify/requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VVENV)
	$(VPY) -m pip install --quiet --upgrade pip
	$(VPY) -m pip install --quiet -r verify/requirements.txt
	$(VPY) -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(VSTAMP)

# (its own numba cache: CI runs it beside make test, and .venv-verify may pin another numba)
verify: $(VSTAMP)
	NUMBA_CACHE_DIR=$(CURDIR)/.numba_cache/verify-$(KERNEL_SOURCES) MPLBACKEND=Agg $(VPY) -m pytest verify -p no:cacheprovider

## make verify-data: rewrite book/data/ross_table1.json from ROSS (commit the result)
verify-data: $(VSTAMP)
	$(VPY) verify/ross_table1.py

## make lab: run the book's notebooks live in JupyterLab (--allow-root only when run as root);
## lab/install.py: JupyterLab saves the widgets' state (lab/overrides.json) and loads BokehJS at start-up
## (lab/rotorlab-bokehjs), so a reopened notebook shows its explorers' sliders and last figures
lab: $(STAMP)
	$(PY) lab/install.py
	$(VENV)/bin/jupyter lab book $(if $(filter 0,$(shell id -u)),--allow-root)

## make browser-test: after make book, the built book and a live JupyterLab in headless Chromium
## (needs Debian's chromium and chromium-driver; skips without them unless CI is set)
browser-test: $(STAMP)
	$(PY) lab/install.py
	$(PY) -m pytest browser_tests -p no:cacheprovider -s

## make bench: the solver benchmark (see benchmarks/newmark.py)
bench: $(STAMP)
	$(PY) benchmarks/newmark.py

## make identify: fit the settings the paper did not state on its own claims; writes
## book/data/identification.json (commit it), which book/identification.ipynb reads (one core, cached)
identify: $(STAMP)
	$(PY) scripts/identify.py

clean:
	rm -rf _build .numba_cache .rotorlab_cache $(VVENV)
