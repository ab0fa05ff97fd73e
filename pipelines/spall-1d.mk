# make spall-1d: plate-impact spall. An Al 1100 flyer strikes an Al 1100 target at rest,
# free faces, 1D strain along z in r-z, multimaterial mode (pipelines/spall-1d/spall-1d.toml);
# the target's voids grow (void growth) where the releases from both free faces meet.
# Stage by stage at SPALL1D_LEVELS cells per mm (h = 0.1 ... 0.0125 mm), and beside it the
# same impact with the target's voids off (no-damage/): crater-post --metrics spall-1d
# measures the spall plane, first failure, peak porosity, the rear free-surface velocity's
# pull-back and spall strength, and the tension that the voids relieve;
# pipelines/spall-1d/spall_1d.py draws and tabulates. Variables:
#   SPALL1D_FLYER_MM (2), SPALL1D_TARGET_MM (6), SPALL1D_SPEED (m/s, 800), SPALL1D_LEVELS
#   (cells per mm: 10 20 40 80), SPALL1D_NODAMAGE_LEVELS (those of the damage-free run; empty: none),
#   SPALL1D_CRACK_LEVELS (those of the run with crack growth, [cracks] enabled, in cracks/;
#   empty: none), SPALL1D_DIR (runs/spall-1d), SET (crater-pre overrides after the pipeline's own).
# Writes $(SPALL1D_DIR)/{summary.json,free_surface*.csv,porosity*.csv,*.png} and
# $(SPALL1D_DIR)/no-damage/summary.json.
SPALL1D_SCENE := pipelines/spall-1d/spall-1d.toml
SPALL1D_FLYER_MM ?= 2
SPALL1D_TARGET_MM ?= 6
SPALL1D_SPEED ?= 800
SPALL1D_LEVELS ?= 10 20 40 80
SPALL1D_NODAMAGE_LEVELS ?= $(SPALL1D_LEVELS)
SPALL1D_CRACK_LEVELS ?= $(SPALL1D_LEVELS)
SPALL1D_DIR ?= $(RUNS)/spall-1d
SPALL1D_PRE = bash pipelines/spall-1d/pre.sh $(BIN)
SPALL1D_ARGS = $(SPALL1D_FLYER_MM) $(SPALL1D_TARGET_MM) $(SPALL1D_SPEED)

.PHONY: spall-1d
spall-1d: $(SPALL1D_DIR)/summary.json

# The geometry, speed and SET of the runs: rewritten only when one of them changes, so
# that a change redoes the runs.
$(SPALL1D_DIR)/params.txt: FORCE
	@mkdir -p $(@D); printf '%s\n' '$(SPALL1D_ARGS) $(subst ','\'',$(SET))' | cmp -s - $@ || \
	  printf '%s\n' '$(SPALL1D_ARGS) $(subst ','\'',$(SET))' > $@

# Stage 1: a level's initial checkpoint (c<cells per mm>), with voids and without.
$(SPALL1D_DIR)/c%/0000.h5: $(SPALL1D_SCENE) $(SPALL1D_DIR)/params.txt
	@$(SPALL1D_PRE) $(@D) $(SPALL1D_ARGS) $* $(SET)
$(SPALL1D_DIR)/no-damage/c%/0000.h5: $(SPALL1D_SCENE) $(SPALL1D_DIR)/params.txt
	@$(SPALL1D_PRE) $(@D) $(SPALL1D_ARGS) $* --set materials.al_target.damage.enabled=false $(SET)
$(SPALL1D_DIR)/cracks/c%/0000.h5: $(SPALL1D_SCENE) $(SPALL1D_DIR)/params.txt
	@$(SPALL1D_PRE) $(@D) $(SPALL1D_ARGS) $* --set cracks.enabled=true $(SET)

$(SPALL1D_DIR)/%/done: $(SPALL1D_DIR)/%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

$(SPALL1D_DIR)/no-damage/summary.json: $(foreach n,$(SPALL1D_NODAMAGE_LEVELS),$(SPALL1D_DIR)/no-damage/c$(n)/done)
	@$(BIN)/crater-post $(foreach n,$(SPALL1D_NODAMAGE_LEVELS),$(SPALL1D_DIR)/no-damage/c$(n)) -o $(@D) --case spall-1d-no-damage \
	  --metrics spall-1d -q --no-plot --no-vtk

# The run with crack growth: the scab's thickness, velocity and momentum per level.
$(SPALL1D_DIR)/cracks/summary.json: $(foreach n,$(SPALL1D_CRACK_LEVELS),$(SPALL1D_DIR)/cracks/c$(n)/done)
	@$(BIN)/crater-post $(foreach n,$(SPALL1D_CRACK_LEVELS),$(SPALL1D_DIR)/cracks/c$(n)) -o $(@D) --case spall-1d-cracks \
	  --metrics spall-1d -q --no-plot

$(SPALL1D_DIR)/summary.json: $(foreach n,$(SPALL1D_LEVELS),$(SPALL1D_DIR)/c$(n)/done) \
  $(if $(SPALL1D_NODAMAGE_LEVELS),$(SPALL1D_DIR)/no-damage/summary.json) \
  $(if $(SPALL1D_CRACK_LEVELS),$(SPALL1D_DIR)/cracks/summary.json)
	@$(BIN)/crater-post $(foreach n,$(SPALL1D_LEVELS),$(SPALL1D_DIR)/c$(n)) -o $(SPALL1D_DIR) --case spall-1d \
	  --metrics spall-1d -q --no-plot
	@$(PY) pipelines/spall-1d/spall_1d.py $(SPALL1D_DIR)

# make spall-1d-study: the spall plane, first failure and pull-back against the void
# growth's initial porosity xi0 and viscosity eta, the impact speed (the threshold: the
# slowest impact that still fails the target), and other flyer/target pairs, each a
# spall-1d run at SPALL1D_STUDY_LEVEL cells per mm without its damage-free partner, in
# runs/spall-1d-study/<variant>/; pipelines/spall-1d/study.py tabulates them
# (runs/spall-1d-study/study.md, study.csv). The base variant is the default run.
SPALL1D_STUDY_DIR := $(RUNS)/spall-1d-study
SPALL1D_STUDY_LEVEL ?= 20
SPALL1D_VG := materials.al_target.damage
spall1d_variant = $(SPALL1D_STUDY_DIR)/$(1)/summary.json
SPALL1D_STUDY_ARGS_base :=
SPALL1D_STUDY_ARGS_xi0-1e-5 := SET='--set $(SPALL1D_VG).initial_porosity=1e-5'
SPALL1D_STUDY_ARGS_xi0-3e-5 := SET='--set $(SPALL1D_VG).initial_porosity=3e-5'
SPALL1D_STUDY_ARGS_xi0-3e-4 := SET='--set $(SPALL1D_VG).initial_porosity=3e-4'
SPALL1D_STUDY_ARGS_xi0-1e-3 := SET='--set $(SPALL1D_VG).initial_porosity=1e-3'
SPALL1D_STUDY_ARGS_eta-0.1 := SET='--set $(SPALL1D_VG).viscosity=0.1'
SPALL1D_STUDY_ARGS_eta-10 := SET='--set $(SPALL1D_VG).viscosity=10.0'
SPALL1D_STUDY_SPEEDS ?= 200 225 250 275 300 400 500 600 1000 1200
$(foreach v,$(SPALL1D_STUDY_SPEEDS),$(eval SPALL1D_STUDY_ARGS_v-$(v) := SPALL1D_SPEED=$(v)))
SPALL1D_STUDY_ARGS_pair-1-4 := SPALL1D_FLYER_MM=1 SPALL1D_TARGET_MM=4
SPALL1D_STUDY_ARGS_pair-3-9 := SPALL1D_FLYER_MM=3 SPALL1D_TARGET_MM=9
SPALL1D_STUDY_VARIANTS ?= base xi0-1e-5 xi0-3e-5 xi0-3e-4 xi0-1e-3 eta-0.1 eta-10 \
  $(foreach v,$(SPALL1D_STUDY_SPEEDS),v-$(v)) pair-1-4 pair-3-9

.PHONY: spall-1d-study
spall-1d-study: $(SPALL1D_STUDY_DIR)/study.md

$(SPALL1D_STUDY_DIR)/%/summary.json: FORCE
	@$(MAKE) --no-print-directory spall-1d SPALL1D_DIR=$(@D) SPALL1D_LEVELS=$(SPALL1D_STUDY_LEVEL) \
	  SPALL1D_NODAMAGE_LEVELS= SPALL1D_CRACK_LEVELS= $(SPALL1D_STUDY_ARGS_$*) > /dev/null

$(SPALL1D_STUDY_DIR)/study.md: $(foreach v,$(SPALL1D_STUDY_VARIANTS),$(call spall1d_variant,$(v)))
	@$(PY) pipelines/spall-1d/study.py $(SPALL1D_STUDY_DIR) $(SPALL1D_STUDY_VARIANTS)
