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

# Until plan execution exists, the demo runs the pipeline as far as it goes:
# load the demo home, answer KnowRob's seed queries, check it with HermiT.
demo: setup
	$(BIN)/homekb info --map demo
	$(BIN)/homekb query --map demo --prolog "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T), findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Points)"
	$(BIN)/homekb query --map demo --prolog "object_dimensions(knowrob:'Drawer13', Depth, Width, Height)"
	$(BIN)/homekb query --map demo --sparql "SELECT ?part WHERE { knowrob:Drawer13 knowrob:properPhysicalParts ?part }"
	$(BIN)/homekb check --map demo

test: setup
	$(BIN)/python -m pytest -q

bench: setup
	$(BIN)/python bench/bench_kb.py
	$(BIN)/python bench/bench_spatial.py
	$(BIN)/python bench/bench_planning.py
	$(BIN)/python bench/bench_policy.py
	$(BIN)/python bench/bench_language.py
	$(BIN)/python bench/search/run.py --homes 10 --pairs 12

lint: setup
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache .hypothesis
