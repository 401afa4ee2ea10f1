# Two commands do the whole set-up:  `make lab`  and  `make test`.
# Both create .venv on first use (and again only when pyproject.toml changes).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
PORT   ?= 8888
# JupyterLab refuses to run as root unless told (containers, CI machines).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root)
# JupyterHub's proxy, configurable-http-proxy, from npm, kept beside the venv: 5.3 needs
# node >= 20; with an older node (Debian 12's is 18) the 4.6 line, which JupyterHub supports too.
NODE_MAJOR  := $(shell node -p 'process.versions.node.split(".")[0]' 2>/dev/null)
CHP_VERSION ?= $(if $(filter 1% 0%,$(NODE_MAJOR)),4.6.3,5.3.0)
CHP_DIR := $(VENV)/chp
CHP     := $(CHP_DIR)/node_modules/.bin/configurable-http-proxy
NPM     := $(shell command -v npm 2>/dev/null)
# axe-core (npm) for the accessibility audit of the browser tests, kept beside the venv too.
AXE_VERSION ?= 4.14.1
AXE_DIR := $(VENV)/axe
AXE     := $(AXE_DIR)/node_modules/axe-core/axe.min.js

SERVE  := --ServerApp.ip=127.0.0.1 --ServerApp.port=$(PORT) $(ROOT_FLAG)

# The student copies: made by nbgrader from notebooks/ (no solution, no hidden test, no
# output), links pointing at the files beside them; git-ignored, never edited by hand, and
# made again when a notebook changes (a copy holding the student's work is kept).
STUDENT ?= student
STUDENT_COPIES := $(STUDENT)/.generated.json
# The student's server: nbgrader's menu, panels and Validate button switched off for it
# (tools/student-server/README.md), not uninstalled.
STUDENT_ENV := JUPYTER_CONFIG_PATH="$(CURDIR)/tools/student-server$${JUPYTER_CONFIG_PATH:+:$$JUPYTER_CONFIG_PATH}"

.PHONY: lab notebook lab-instructor test test-fast bench bench-class hub course student site site-serve clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[notebook,test,classroom,hub,site]'
	$(PY) -m graphics_transforms._jupyter_server >/dev/null
	touch $(STAMP)

$(CHP):
	@test -n "$(NPM)" || { echo "npm not found: the hub's proxy comes from npm" \
	    "(Debian/Ubuntu: apt-get install nodejs npm)" >&2; exit 1; }
	npm install --prefix $(CHP_DIR) --no-audit --no-fund --loglevel=error \
	    configurable-http-proxy@$(CHP_VERSION)

$(AXE):
	@test -n "$(NPM)" || { echo "npm not found: the accessibility audit's axe-core comes" \
	    "from npm (Debian/Ubuntu: apt-get install nodejs npm)" >&2; exit 1; }
	npm install --prefix $(AXE_DIR) --no-audit --no-fund --loglevel=error \
	    axe-core@$(AXE_VERSION)

## make lab: the student copies (student/) in JupyterLab (localhost only, with its token)
lab: $(STUDENT_COPIES)
	$(STUDENT_ENV) $(VENV)/bin/jupyter lab $(SERVE) --ServerApp.root_dir=$(STUDENT)

## make notebook: the student copies in Jupyter Notebook 7 (the same server, another client)
notebook: $(STUDENT_COPIES)
	$(STUDENT_ENV) $(VENV)/bin/jupyter notebook $(SERVE) --ServerApp.root_dir=$(STUDENT)

## make lab-instructor: notebooks/ (the complete notebooks, solutions included) in JupyterLab
## with nbgrader's tools (Nbgrader menu, Create Assignment panel, Validate)
lab-instructor: $(STAMP)
	$(VENV)/bin/jupyter lab $(SERVE) --ServerApp.root_dir=notebooks

$(STUDENT_COPIES): $(STAMP) $(wildcard notebooks/*.ipynb) tools/make_course.py tools/nbgrader_links.py
	$(PY) tools/make_course.py course --update --student-dir $(STUDENT)

## make test: unit tests, nbval over notebooks/, the browser tests and a class of two on a
## real JupyterHub (its proxy is installed from npm when npm exists; else that test skips),
## with axe-core (npm too) auditing every notebook's rendered outputs in the browser tests
test: $(STAMP) $(if $(NPM),$(CHP) $(AXE))
	$(PY) -m pytest -n 2 --dist loadscope --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg tests notebooks

## make test-fast: unit tests only (no notebooks, no browser, no nbgrader cycle, no site build)
test-fast: $(STAMP)
	$(PY) -m pytest tests -m "not browser and not classroom and not hub and not site"

## make bench: the side-by-side benchmarks (by hand, not part of the tests)
bench: $(STAMP)
	$(PY) benchmarks/bench_core.py
	$(PY) benchmarks/bench_views.py
	$(PY) benchmarks/bench_gimbal.py
	$(PY) benchmarks/bench_slerp.py
	$(PY) benchmarks/bench_drift.py

## make bench-class [STUDENTS=10 RATE=10 DURATION=20 NOTEBOOK=04_gimbal_lock.ipynb]: a class
## on a real JupyterHub, each student moving the notebook's main slider, one of them in
## headless Chromium (minutes; see benchmarks/bench_class.py)
STUDENTS ?= 10
RATE     ?= 10
DURATION ?= 20
NOTEBOOK ?= 04_gimbal_lock.ipynb
bench-class: $(STAMP) $(CHP)
	$(PY) benchmarks/bench_class.py --students $(STUDENTS) --rate $(RATE) \
	    --seconds $(DURATION) --notebook $(NOTEBOOK)

## make hub [USERS=3 HUB_PORT=8000 COPIES=student]: a class rehearsal on this machine:
## JupyterHub + configurable-http-proxy on 127.0.0.1, users student01..NN with a shared
## password (printed), each with the student copies of the notebooks in .hub/home/<user>/
## (COPIES=complete: copies of notebooks/). Ctrl-C stops everything.
USERS    ?= 3
HUB_PORT ?= 8000
COPIES   ?= student
hub: $(STAMP) $(CHP)
	$(PY) hub/classhub.py --users $(USERS) --port $(HUB_PORT) --copies $(COPIES)

## make course COURSE=~/my-course: an nbgrader course folder, one assignment per notebook
## (nbgrader_config.py, source/<notebook>/<notebook>.ipynb). A source notebook you edited is
## kept unless UPDATE=1; the default course/ (generated, not in git) always follows notebooks/.
COURSE ?= course
UPDATE ?= $(if $(filter course,$(COURSE)),1)
course: $(STAMP)
	$(PY) tools/make_course.py '$(COURSE)' $(if $(UPDATE),--update)

## make student [COURSE=...]: the student release, made by nbgrader generate_assignment,
## in $(COURSE)/release/<notebook>/<notebook>.ipynb (solutions and every output removed);
## with the default course/ also the flat student copies in $(STUDENT)/ (what make lab opens)
student: $(STAMP)
	$(PY) tools/make_course.py '$(COURSE)' $(if $(UPDATE),--update) --release \
	    $(if $(filter course,$(COURSE)),--student-dir $(STUDENT))

## make site: the course (00-05) as a static website in _site/html (not in git), built
## offline with Jupyter Book 1 from the notebooks executed in a kernel; each live view is a
## k3d WebGL page that still turns. LIVE_URL='https://hub/.../{path}' sets the "run live" links.
## make site-serve [SITE_PORT=8000]: serve _site/html on 127.0.0.1 for a look
SITE_PORT ?= 8000
site: $(STAMP)
	$(PY) tools/build_site.py --out _site $(if $(LIVE_URL),--live-url '$(LIVE_URL)')

site-serve: $(STAMP)
	$(PY) tools/build_site.py --out _site --serve-only --serve $(SITE_PORT)

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
