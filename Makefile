# crater: set-up, build, test and the validation pipelines.
#   make run    set-up, Release build, the default pipeline; prints where the results are
#   make test   set-up, build, ctest
# Each pipeline lives in pipelines/<case>.mk and writes runs/<case>/.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
BIN := $(CURDIR)/$(BUILD)/bin
PY := /usr/bin/python3
RUNS := $(CURDIR)/runs
export OMP_NUM_THREADS ?= $(JOBS)

.PHONY: setup build test run clean stage-bin
DEFAULT_PIPELINE ?= taylor-coarse

setup:
	@bash tools/setup.sh

$(BUILD)/build.ninja:
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null

build: setup $(BUILD)/build.ninja
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && OMP_WAIT_POLICY=passive ctest --output-on-failure -j $(JOBS)

run: build
	@$(MAKE) --no-print-directory $(DEFAULT_PIPELINE)
	@echo "results of '$(DEFAULT_PIPELINE)':"
	@echo "  summary:  runs/$(DEFAULT_PIPELINE)/summary.json"
	@echo "  ParaView: runs/$(DEFAULT_PIPELINE)/paraview/$(DEFAULT_PIPELINE).pvd"
	@echo "  plots:    runs/$(DEFAULT_PIPELINE)/*.png"

# The three stage programs, for the staged pipelines.
stage-bin: $(BUILD)/build.ninja
	@cmake --build $(BUILD) -j $(JOBS) --target crater-pre crater-solve crater-post

clean:
	rm -rf $(BUILD) runs

# Pipeline stages are files; keep the intermediate ones (scenes, initial checkpoints).
.SECONDARY:

# SET='--set KEY=VALUE ...': scene overrides (crater-pre --set) that every staged pipeline
# passes to crater-pre after its own (so they win), e.g. make taylor SET='--set solver.cfl=0.4'.
# SET is pasted into the shell command: quote a VALUE with spaces or double quotes,
# SET="--set 'body.cylinder.velocity[1]=\"-250 m/s\"'". Each pipeline's first stage depends
# on $(RUNS)/<case>/set.txt, rewritten only when SET changes, so a changed SET redoes the run.
SET ?=
.PHONY: FORCE
$(RUNS)/%/set.txt: FORCE
	@mkdir -p $(@D); printf '%s\n' '$(subst ','\'',$(SET))' | cmp -s - $@ || printf '%s\n' '$(subst ','\'',$(SET))' > $@

include $(wildcard pipelines/*.mk)
