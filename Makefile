# carebook: two commands on a fresh machine -- `make demo` and `make test`.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.carebook-installed

.PHONY: demo test unit browser notebooks lint lab clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/carebook demo --out out

test: $(STAMP) lint unit notebooks

unit: $(STAMP) browser
	$(BIN)/python -m pytest

browser:
	command -v chromium >/dev/null || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium)

notebooks: $(STAMP)
	CAREBOOK_TEST=1 $(BIN)/python -m pytest --nbval-lax --nbval-current-env notebooks/

lint: $(STAMP)
	$(BIN)/ruff check carebook tests
	$(BIN)/python -m carebook.notebook_lint notebooks

lab: $(STAMP)
	$(BIN)/jupyter lab notebooks/

clean:
	rm -rf $(VENV) out build dist
