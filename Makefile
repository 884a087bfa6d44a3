# Two commands do all the set-up on a fresh clone:
#   make lab    create/refresh the virtual environment and open the student copies (no solutions) in JupyterLab
#   make test   create/refresh the same environment and run every test
# Other targets: make unit (the fast loop: no notebooks, no browser, no npm), make lint (ruff, mypy), make student (student copies), make lab-instructor (the sources, with solutions), make course (an nbgrader course), make book (static site in site/), make figures, make bench.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip install -q --disable-pip-version-check

.PHONY: lab lab-instructor course test unit lint student book book-instructor handout figures bench clean venv venv-teach venv-book venv-test venv-unit

$(PY):
	$(PYTHON) -m venv $(VENV)

$(VENV)/.stamp-lab: requirements.txt pyproject.toml | $(PY)
	$(PIP) -r requirements.txt
	touch $@

$(VENV)/.stamp-teach: requirements.txt requirements-teach.txt pyproject.toml | $(PY)
	$(PIP) -r requirements-teach.txt
	touch $@ $(VENV)/.stamp-lab

# MathJax for the offline book comes from the npm registry as a tarball kept in the venv
MATHJAX := $(VENV)/share/nblib-book/mathjax-3.2.2.tgz
$(MATHJAX): | $(PY)
	mkdir -p $(dir $@)
	cd $(dir $@) && npm pack --silent mathjax@3.2.2 >/dev/null

$(VENV)/.stamp-book: requirements.txt requirements-book.txt pyproject.toml $(MATHJAX) | $(PY)
	$(PIP) -r requirements-book.txt
	touch $@ $(VENV)/.stamp-lab

$(VENV)/.stamp-test: requirements.txt requirements-teach.txt requirements-book.txt requirements-test.txt requirements-lint.txt pyproject.toml $(MATHJAX) | $(PY)
	$(PIP) -r requirements-test.txt
	touch $@ $(VENV)/.stamp-teach $(VENV)/.stamp-book $(VENV)/.stamp-lab

# the unit loop needs no npm: the test packages without the book's MathJax tarball
$(VENV)/.stamp-unit: requirements.txt requirements-teach.txt requirements-book.txt requirements-test.txt requirements-lint.txt pyproject.toml | $(PY)
	$(PIP) -r requirements-test.txt
	touch $@

venv: $(VENV)/.stamp-lab
venv-teach: $(VENV)/.stamp-teach
venv-book: $(VENV)/.stamp-book
venv-test: $(VENV)/.stamp-test
venv-unit: $(VENV)/.stamp-unit

# make lint: ruff (lint + format check, notebooks included) and mypy on nblib/; settings in pyproject.toml
$(VENV)/.stamp-lint: requirements-lint.txt | $(PY)
	$(PIP) -r requirements-lint.txt
	touch $@

lint: venv $(VENV)/.stamp-lint
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/mypy

# as root (containers, CI boxes) JupyterLab refuses to start without --allow-root
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root)

# make lab opens the student copies in student/ (made on first use and then kept: a student's work is never
# replaced; `make student` rebuilds them). The instructor's sources, with solutions and hidden tests: make lab-instructor.
lab: venv-teach
	test -d student || $(PY) tools/nbtool.py student --out student
	$(VENV)/bin/jupyter lab --notebook-dir=student $(ROOT_FLAG) $(LAB_ARGS)

lab-instructor: venv-teach
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks $(ROOT_FLAG) $(LAB_ARGS)

# the test runs write nothing into the checkout (no __pycache__ beside the sources)
test unit: export PYTHONDONTWRITEBYTECODE = 1

# everything: the doctests, tests/ (all of it, browser included) and every notebook under nbval;
# --dist loadfile keeps a file on one worker (a notebook's cells in one kernel, a browser module's
# Lab server); --no-loadscope-reorder hands the files out in the order tests/conftest.py gives
# them (the slow ones first, longest first: SLOW_FILES) instead of most-tests-first.
TEST_PATHS := nblib tests notebooks
test: venv-test
	$(PY) -m pytest -n 2 --dist loadfile --no-loadscope-reorder $(TEST_PATHS) $(PYTEST_ARGS)

# the developer's loop = a plain `pytest` (pyproject's testpaths): core, plot, widgets and project
# tests and the doctests; no notebook, no browser, no npm
unit: venv-unit
	$(PY) -m pytest -n 2 $(PYTEST_ARGS)

student: venv-teach
	$(PY) tools/nbtool.py student --out student

# an nbgrader course directory in course/ (config + one assignment per chapter; CHAPTERS="01 05" for some)
course: venv-teach
	$(PY) tools/course.py --out course $(CHAPTERS)

figures: venv
	$(PY) -m nblib figures --out figures-out

book: venv-book
	$(PY) tools/build_book.py --out site

# the edition with the model solutions, for instructors only (do not publish it to students)
book-instructor: venv-book
	$(PY) tools/build_book.py --edition instructor --out site-instructor

# a chapter as a PDF handout, e.g. make handout CHAPTER=05 (needs make book first)
handout: venv-book
	$(PY) tools/build_book.py --pdf $(CHAPTER) --out handouts

# an existing test venv is used as it is (its stamp is older than the requirements after nearly any
# edit, and a reinstall with npm's MathJax step is not what a benchmark wants); none: the unit venv
bench: $(if $(wildcard $(VENV)/.stamp-test $(VENV)/.stamp-unit),,venv-unit)
	$(PY) benchmarks/run.py

clean:
	rm -rf student figures-out e2e-artifacts .pytest_cache site site-instructor handouts build
