# Wallbuilder: the two set-up commands are `make run` and `make test`.
# Each creates .venv when missing and installs the project into it from the lock files
# (requirements/*.lock: exact versions of everything, build tools included), so a fresh clone
# gets the versions CI last passed with. `make lock` adds what pyproject.toml newly asks for;
# `make lock-upgrade` moves every pin to the newest release allowed by pyproject.toml.
VENV   ?= .venv
PY     := $(VENV)/bin/python
WB     := $(VENV)/bin/wallbuilder
STAMP  := $(VENV)/.installed
TSTAMP := $(VENV)/.installed-test
RUN_LOCK  := requirements/run.lock
TEST_LOCK := requirements/test.lock
PIP    := $(PY) -m pip --disable-pip-version-check
UV_VERSION := 0.13.15
LOCK_ARGS  := --python-version 3.11 --custom-compile-command "make lock" -q

.PHONY: run test test-random bench install clean console lock lock-upgrade docs generators

# pip first (its own pin), then the locked set, then the project itself without resolving
# anything (--no-deps) and with the locked setuptools (--no-build-isolation); pip check fails
# when the lock misses something pyproject.toml asks for.
define install_locked
	test -x $(PY) || python3 -m venv $(VENV)
	$(PIP) install -q "$$(grep -m1 '^pip==' $(1))"
	$(PIP) install -q -r $(1)
	$(PIP) install -q --no-deps --no-build-isolation -e .
	$(PIP) check
endef

$(STAMP): pyproject.toml $(RUN_LOCK) motion/control/_servo.c sim/_plantstep.c
	$(call install_locked,$(RUN_LOCK))
	touch $@

$(TSTAMP): $(TEST_LOCK) $(STAMP)
	$(call install_locked,$(TEST_LOCK))
	touch $@

install: $(STAMP)

run: $(STAMP)
	$(WB) db upgrade
	$(WB) materials load
	$(WB) keys dev
	$(WB) serve --host 127.0.0.1 --port 8000

# The suite runs on TEST_WORKERS processes (pytest-xdist; 2, the CI machine's cores), each test
# module on one of them (--dist loadfile: a module's fixtures are set up once, its tests run in
# order); tests/conftest.py hands the minute-long modules out first. TEST_WORKERS=0: one process.
# The suite runs with byte-code caches (PYTHONDONTWRITEBYTECODE cleared for it): with the variable
# set and no __pycache__/ (a clean clone), every process the suite starts compiles the project's
# modules again: each worker's collection (24 -> 10 s of CPU with the caches), each CLI, batch job
# process and service (~0.6 s a process). __pycache__/ is ignored by git.
TEST_WORKERS ?= 2
test: $(TSTAMP)
	PYTHONDONTWRITEBYTECODE= $(VENV)/bin/pytest $(if $(filter-out 0,$(TEST_WORKERS)),-n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder)

# the suite in a random order (pytest-random-order; the seed is printed, rerun with
# `$(VENV)/bin/pytest --random-order-seed=N`)
test-random: $(TSTAMP)
	PYTHONDONTWRITEBYTECODE= $(VENV)/bin/pytest --random-order

# The client generators that tests/service/test_generated_client.py drives, each in its own
# place (openapi-python-client pins httpx/typer below the service's): a venv from
# requirements/generators.lock and openapi-typescript + tsc from requirements/typescript's npm
# lock. The test finds them through OPENAPI_PYTHON_CLIENT, OPENAPI_TYPESCRIPT and TSC (.ci/run
# sets them), else on PATH, else it is skipped.
GEN := $(VENV)/generators
generators: $(GEN)/.installed
$(GEN)/.installed: requirements/generators.lock requirements/typescript/package-lock.json
	test -x $(GEN)/py/bin/python || python3 -m venv $(GEN)/py
	$(GEN)/py/bin/python -m pip --disable-pip-version-check install -q -r requirements/generators.lock
	mkdir -p $(GEN)/ts && cp requirements/typescript/package.json requirements/typescript/package-lock.json $(GEN)/ts/
	cd $(GEN)/ts && npm ci --no-audit --no-fund --silent
	touch $@

# Refresh the lock files with uv (from PyPI). test.lock is the whole set (runtime, test
# extras, build tools); run.lock is the runtime part of it at the same versions.
lock lock-upgrade:
	test -x $(PY) || python3 -m venv $(VENV)
	$(PIP) install -q uv==$(UV_VERSION)
	$(VENV)/bin/uv pip compile $(LOCK_ARGS) $(if $(filter lock-upgrade,$@),--upgrade) --extra test \
	    pyproject.toml requirements/build.in -o $(TEST_LOCK)
	$(VENV)/bin/uv pip compile $(LOCK_ARGS) -c $(TEST_LOCK) pyproject.toml requirements/build.in -o $(RUN_LOCK)
	$(VENV)/bin/uv pip compile $(LOCK_ARGS) $(if $(filter lock-upgrade,$@),--upgrade) requirements/generators.in -o requirements/generators.lock

# rewrite the sample outputs in README.md and docs/ from what the commands print today
docs: $(STAMP)
	$(PY) docs/samples.py
	$(PY) docs/modules.py

bench: $(STAMP)
	$(PY) benchmarks/run_all.py

clean:
	rm -rf var .pytest_cache .hypothesis

# Rebuild the console's 3D-view bundle (three.js + esbuild from the npm registry); the result,
# service/static/vendor/viewer.js, is committed so that running the service needs no Node.js.
console:
	cd console && npm ci --no-audit --no-fund && npm run build
