# Two commands for a fresh machine:
#   make paper   set up and reproduce the paper (the main job)
#   make test    set up and run every test (C++ and Python)
# Both bootstrap a local virtual environment (.venv) idempotently.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.dlsm-installed
SOURCES := $(shell find core bindings analysis -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.py' -o -name 'CMakeLists.txt' \)) CMakeLists.txt pyproject.toml
JOBS   ?= 2

export MPLBACKEND := Agg
export HDF5_USE_FILE_LOCKING := FALSE

.PHONY: setup gtest test test-cpp test-python test-slurm paper paper-ci paper-status demo bench ceiling clean

setup: $(STAMP)

$(STAMP): $(SOURCES)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test,workflow]'
	touch $@

# GoogleTest comes from Debian's libgtest-dev when it is missing (needs root or sudo).
gtest:
	@if [ ! -f /usr/include/gtest/gtest.h ]; then \
	  echo "installing GoogleTest (libgtest-dev)"; \
	  if [ "$$(id -u)" = 0 ]; then apt-get install -y -q libgtest-dev >/dev/null || (apt-get update -q && apt-get install -y -q libgtest-dev >/dev/null); \
	  else sudo apt-get install -y -q libgtest-dev >/dev/null; fi; \
	fi

test-cpp: setup gtest
	$(VENV)/bin/cmake -S . -B build-cpp -G Ninja -DDLSM_BUILD_TESTS=ON -DDLSM_BUILD_PYTHON=OFF \
	  -DPython_EXECUTABLE=$(abspath $(PY)) > build-cpp.log 2>&1 || (cat build-cpp.log; exit 1)
	$(VENV)/bin/cmake --build build-cpp -j $(JOBS)
	cd build-cpp && ../$(VENV)/bin/ctest --output-on-failure -j 1

test-python: setup
	$(PY) -m pytest -q

test: test-cpp test-python

# Not part of `make test`: the reduced workflow through a real one-node SLURM started on this
# machine (installs slurm-wlm and munge when missing; needs root or sudo), then stopped.
test-slurm: setup
	tests/slurm/run_reduced_workflow.sh

demo: setup
	$(VENV)/bin/dlsm run config/scenes/demo.yaml -o results/demo.nc

bench: setup
	$(VENV)/bin/dlsm bench --json

# The sweep-ceiling probe (tests/bench/sweep_ceiling.cpp): how fast an idealised kernel of the
# bond sweep runs on this machine, each variant with 1 and 2 threads, one JSON line each.
ceiling: test-cpp
	@for v in exact lane-major no-bond-data no-divider; do for s in "" --shear; do for t in 1 2; do \
	  build-cpp/tests/bench/dlsm_sweep_ceiling --variant $$v $$s --threads $$t || exit 1; done; done; done

# Both resume where they stopped when run again, after a hard kill too (workflow/run_resumable.sh).
# paper/ is one make paper of one commit: a tree with uncommitted changes to what the results
# depend on is refused (ALLOW_DIRTY=1 runs it anyway, and provenance.json says so). Run files made
# by other simulation code are removed first; all analysis reruns when any code it depends on
# changed (dlsm.workflow.code_version), the simulations only when theirs did.
paper: setup
	dirty=; $(PY) -m dlsm.workflow.paper_status --check-clean > /dev/null || \
	  { [ "$(ALLOW_DIRTY)" = 1 ] && dirty=--dirty-start; } || exit 1; \
	start=$$(date +%s); commit=$$(git rev-parse HEAD); \
	  $(PY) -m dlsm.workflow.paper_status --remove-stale-runs && \
	  PATH=$(abspath $(VENV))/bin:$$PATH workflow/run_resumable.sh --cores $(JOBS) && \
	  $(PY) -m dlsm.workflow.paper_status --record --since $$commit $$dirty --wall-seconds $$(( $$(date +%s) - start ))

paper-status: setup
	$(PY) -m dlsm.workflow.paper_status

paper-ci: setup
	PATH=$(abspath $(VENV))/bin:$$PATH workflow/run_resumable.sh --cores $(JOBS) --configfile config/ci.yaml

clean:
	rm -rf build build-cpp build-cpp.log results .snakemake
