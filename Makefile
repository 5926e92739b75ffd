# grasp2d: the README's Quick start is `make demo` and `make test`.
#
# Needs only python3 (>= 3.11, with venv), cargo and make: pip fetches maturin (the build
# backend) and the Python dependencies from PyPI, cargo the crates from crates.io. The
# package is built once as a wheel into dist/ (a release build by maturin) and that wheel is
# installed into .venv; both are redone only when a source file changes (stamp files).

PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
PIP := $(BIN)/python -m pip --disable-pip-version-check

# Everything the installed package is built from.
SOURCES := pyproject.toml Cargo.toml Cargo.lock README.md LICENSE-MIT LICENSE-APACHE \
	$(shell find crates python -type f \( -name '*.rs' -o -name '*.py' -o -name '*.toml' \) \
		-not -path '*/__pycache__/*' 2>/dev/null)

.PHONY: demo test lint install wheel docs clean web web-test web-screenshots
# The install steps share one venv and pip must not run twice at once, even under make -j.
.NOTPARALLEL:

## demo: install the package into .venv and solve the papers' worked examples; the report goes
## into grasp2d-demo/ (rewritten by each run)
demo: $(VENV)/.installed
	$(BIN)/grasp2d demo --out grasp2d-demo --force

## test: install (with the test extras), then the Rust tests and the Python tests
# Both suites run even if the first fails; the target fails if either does.
# (grasp2d-py is a cdylib for Python, tested through pytest, so cargo skips it.)
test: $(VENV)/.installed $(VENV)/.test-deps
	@status=0; \
	echo "cargo test --workspace --exclude grasp2d-py"; \
	cargo test --workspace --exclude grasp2d-py || status=1; \
	echo "$(BIN)/pytest"; \
	$(BIN)/pytest || status=1; \
	exit $$status

## lint: rustfmt, clippy and rustdoc (warnings are errors), ruff and mypy (the package with the
## stubs of grasp2d._core, the tests, the bench; configured in pyproject.toml). The doc tests
## (each module's example) run with `make test`.
lint: $(VENV)/.test-deps
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
	$(BIN)/ruff check .
	$(BIN)/mypy python/grasp2d tests bench/*.py

## install: only the install step of demo and test
install: $(VENV)/.installed

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

## wheel: the abi3 wheel (one file for every CPython >= 3.10, no Rust needed to install it)
## and the sdist, built by maturin into dist/
wheel: dist/.built

# maturin (the build backend, its version range read from pyproject.toml's build-system) in
# .venv; cargo keeps its work in target/, so a rebuild after a change is incremental. The old
# wheel and sdist are removed first, so dist/ holds exactly the current pair.
$(VENV)/.maturin: $(BIN)/python pyproject.toml
	$(BIN)/python -c "import tomllib; \
		print('\n'.join(tomllib.load(open('pyproject.toml', 'rb'))['build-system']['requires']))" \
		> $(VENV)/build-requirements.txt
	$(PIP) install -r $(VENV)/build-requirements.txt
	touch $@

dist/.built: $(VENV)/.maturin $(SOURCES)
	rm -f dist/grasp2d-*.whl dist/grasp2d-*.tar.gz
	$(BIN)/maturin build --release --out dist
	$(BIN)/maturin sdist --out dist
	touch $@

# The wheel of dist/ installed (reinstalled in place: same version, new build), with the `io`
# and `image` extras (files: SVG, DXF, image masks; shapely), which the tests use, and
# `catalog` (Dask, pandas, pyarrow: `grasp2d catalog`).
$(VENV)/.installed: dist/.built
	$(PIP) install --force-reinstall --no-deps dist/grasp2d-*.whl
	$(PIP) install "$$(ls dist/grasp2d-*.whl)[io,image,catalog]"
	touch $@

# The `test`, `io` and `image` extras of pyproject.toml (pytest, hypothesis, scipy, ruff; shapely,
# ezdxf; scikit-image, pillow), read from the file itself so the lists live in one place.
# And librsvg's rsvg-convert (Debian's librsvg2-bin, as root): the independent renderer the
# import fidelity tests compare the SVG importer with (tests/test_import_fidelity.py).
$(VENV)/.test-deps: $(BIN)/python pyproject.toml
	$(BIN)/python -c "import tomllib; \
		deps = tomllib.load(open('pyproject.toml', 'rb'))['project']['optional-dependencies']; \
		print('\n'.join(deps['test'] + deps['io'] + deps['image'] + deps['catalog']))" > $(VENV)/test-requirements.txt
	$(PIP) install -r $(VENV)/test-requirements.txt
	command -v rsvg-convert >/dev/null || { apt-get update -qq && apt-get install -y -qq librsvg2-bin; } \
		|| echo "rsvg-convert not installed: the SVG fidelity tests will be skipped"
	touch $@

## docs: the manual, offline, into site/ (open site/index.html): mkdocs-material with
## mkdocstrings (mkdocs.yml; the pages generated from the code by docs/hooks.py), the rustdoc
## of the crates and the demo's figures; --strict fails on any broken internal link.
docs: $(VENV)/.installed $(VENV)/.docs-deps
	cargo doc --no-deps -p grasp2d -p grasp2d-json
	$(BIN)/grasp2d demo --out target/docs-demo --force > /dev/null
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --clean

# The `docs` extra of pyproject.toml (mkdocs, mkdocs-material, mkdocstrings[python]).
$(VENV)/.docs-deps: $(BIN)/python pyproject.toml
	$(BIN)/python -c "import tomllib; \
		print('\n'.join(tomllib.load(open('pyproject.toml', 'rb'))['project']['optional-dependencies']['docs']))" \
		> $(VENV)/docs-requirements.txt
	$(PIP) install -r $(VENV)/docs-requirements.txt
	touch $@

## web: build the browser playground into web/dist/ (web/build.sh): the JSON front end in
## WebAssembly, its glue and the page. Installs what is missing: Debian's rustc-web, cargo-web,
## rust-web-src (and lld) with apt-get, as root; wasm-bindgen-cli with cargo, once.
web:
	bash web/build.sh

## web-test: the playground in Debian's headless chromium (installed if missing, as root)
## against the native CLI of .venv (web/test/playground.test.mjs).
web-test: web $(VENV)/.installed web/test/node_modules/.installed
	cd web/test && node --test --test-concurrency=1 playground.test.mjs

## web-screenshots: web-test, writing the screenshots of the main states into docs/images/
web-screenshots: web $(VENV)/.installed web/test/node_modules/.installed
	cd web/test && GRASP2D_SCREENSHOTS=$(CURDIR)/target/web-screenshots \
		node --test --test-concurrency=1 playground.test.mjs
	bash web/test/shrink.sh target/web-screenshots docs/images

web/test/node_modules/.installed: web/test/package.json web/test/package-lock.json web/test/setup.sh
	bash web/test/setup.sh
	touch $@

## clean: remove .venv, cargo's target/, dist/ and site/
clean:
	rm -rf $(VENV) target dist site web/dist web/test/node_modules
