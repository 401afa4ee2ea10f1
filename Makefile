# Two commands do the whole set-up:  `make lab`  and  `make test`.
# Both create .venv on first use (and again only when pyproject.toml changes).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
PORT   ?= 8888
# JupyterLab refuses to run as root unless told (containers, CI machines).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root)

.PHONY: lab test test-fast bench student clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[notebook,test]'
	touch $(STAMP)

## make lab: open the notebooks in JupyterLab (localhost only, with its token)
lab: $(STAMP)
	$(VENV)/bin/jupyter lab --ServerApp.ip=127.0.0.1 --ServerApp.port=$(PORT) \
	    --ServerApp.root_dir=notebooks $(ROOT_FLAG)

## make test: unit tests, nbval over notebooks/, and the browser tests
test: $(STAMP)
	$(PY) -m pytest --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg tests notebooks

## make test-fast: unit tests only (no notebooks, no browser)
test-fast: $(STAMP)
	$(PY) -m pytest tests -m "not browser"

## make bench: the side-by-side benchmarks (by hand, not part of the tests)
bench: $(STAMP)
	$(PY) benchmarks/bench_core.py
	$(PY) benchmarks/bench_views.py

## make student: student copies of the notebooks (solutions stubbed out) in student/
student:
	$(PYTHON) tools/make_student_copies.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
