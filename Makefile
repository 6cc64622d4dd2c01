# homekb: set-up, demo, tests and benchmarks. `make demo` and `make test` do all
# set-up on a fresh Debian machine (as root they install SWI-Prolog and Java with apt).

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.homekb-installed
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup system-deps demo test bench lint clean

setup: system-deps $(STAMP)

system-deps:
	@if ! command -v swipl >/dev/null 2>&1; then \
		echo "installing SWI-Prolog (swi-prolog-nox) with apt"; \
		$(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq swi-prolog-nox; \
	fi
	@if ! command -v java >/dev/null 2>&1; then \
		echo "installing Java (for the HermiT reasoner) with apt"; \
		$(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq default-jre-headless; \
	fi
	@if [ ! -f /usr/share/wordnet/index.noun ]; then \
		echo "installing WordNet (wordnet-base, for language grounding) with apt"; \
		$(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends wordnet-base; \
	fi

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev]'
	@touch $(STAMP)

# The demo: one of KnowRob's seed queries on the demo home, then plan-and-execute of the
# demo task on the simulated robot (Cup81 from the counter into Drawer50, which must be
# opened and closed; the milk from the kitchen table into the refrigerator): each step
# as it runs, then the goal checked against the simulated state.
demo: setup
	$(BIN)/homekb query --map demo --prolog "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T), findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Points)"
	$(BIN)/homekb run "(and (in Cup81 Drawer50) (in CowsMilk-Product101 Refrigerator20))" --map demo

# On every core (pytest-xdist), each test file on one worker so that a file's
# module-scoped fixtures (a loaded home, a simulated run) are built once.
test: setup
	$(BIN)/python -m pytest -q -n auto --dist loadfile

bench: setup
	$(BIN)/python bench/bench_kb.py
	$(BIN)/python bench/bench_spatial.py
	$(BIN)/python bench/bench_planning.py
	$(BIN)/python bench/bench_policy.py
	$(BIN)/python bench/bench_run.py
	$(BIN)/python bench/bench_language.py
	$(BIN)/python bench/bench_ask.py
	$(BIN)/python bench/search/run.py --homes 10 --pairs 12

lint: setup
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache .hypothesis
