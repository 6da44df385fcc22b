# barkscan — the two commands a newcomer needs: `make demo` and `make test`.
# Each runs `setup` first; `setup` is idempotent (a stamp file tracks pyproject.toml).

PY      ?= python3
VENV    ?= .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.barkscan-installed
APT_PKGS := aravis-tools gir1.2-aravis-0.8 libgirepository1.0-dev libcairo2-dev pkg-config systemd
DEMO_DIR ?= out/demo
# Pin BLAS / OpenMP / OpenCV to the two cores of the companion computer.
export OMP_NUM_THREADS ?= 2
# pytest-xdist workers of `make test` (tests/conftest.py groups the tests that share a resource);
# the flight tests wait on real time, so two workers overlap them with the computing ones.
TEST_WORKERS ?= 2

.PHONY: setup apt venv demo demo-flight test test-fast lint bench clean

setup: apt $(STAMP)

# Debian packages only when missing (dpkg-query is cheap); needs root, as on the drone image and CI.
apt:
	@missing=""; for p in $(APT_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "apt-get install:$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $$missing; \
	fi

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[train,test]'
	# MAVProxy (the ground station the tests attach) without its GUI requirements: its opencv-python would
	# overwrite opencv-contrib-python-headless's cv2.
	$(BIN)/python -m pip install -q --no-deps MAVProxy==1.8.75 defusedxml pynmeagps
	touch $(STAMP)

demo: setup
	$(BIN)/barkscan demo --out $(DEMO_DIR)

demo-flight: setup
	$(BIN)/barkscan fly-sim --trees 6 --out out/flight
	$(BIN)/barkscan report out/flight/barkscan.sqlite --out out/flight/report

# Everything: lint and types first (seconds), then the whole suite.
test: setup lint
	$(BIN)/python -m pytest -q -p no:cacheprovider -n $(TEST_WORKERS) --dist loadgroup

lint: setup
	$(BIN)/ruff check .
	$(BIN)/mypy

# The unit tier: no slow test, no torch import (tests/conftest.py checks that); the Aravis
# fake-camera tests that are quick stay in.
test-fast: setup
	$(BIN)/python -m pytest -q -p no:cacheprovider -m "not slow and not torch"

bench: setup
	$(BIN)/barkscan bench --out out/bench

clean:
	rm -rf out .pytest_cache .hypothesis
