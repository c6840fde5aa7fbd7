# Wallbuilder: the two set-up commands are `make run` and `make test`.
# Each creates .venv when missing and installs the project into it.
VENV   := .venv
PY     := $(VENV)/bin/python
WB     := $(VENV)/bin/wallbuilder
STAMP  := $(VENV)/.installed
TSTAMP := $(VENV)/.installed-test

.PHONY: run test bench install clean console

$(STAMP): pyproject.toml motion/control/_servo.c sim/_plantstep.c
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e .
	touch $@

$(TSTAMP): pyproject.toml $(STAMP)
	$(PY) -m pip install -q -e '.[test]'
	touch $@

install: $(STAMP)

run: $(STAMP)
	$(WB) db upgrade
	$(WB) materials load
	$(WB) keys dev
	$(WB) serve --host 127.0.0.1 --port 8000

test: $(TSTAMP)
	$(VENV)/bin/pytest

bench: $(STAMP)
	$(PY) benchmarks/run_all.py

clean:
	rm -rf var .pytest_cache .hypothesis

# Rebuild the console's 3D-view bundle (three.js + esbuild from the npm registry); the result,
# service/static/vendor/viewer.js, is committed so that running the service needs no Node.js.
console:
	cd console && npm ci --no-audit --no-fund && npm run build
