# make plugging: the paper's plugging case (section 4.2, table 6), pipelines/plugging/
# plugging.toml: a blunt 20 x 80 mm Arne tool-steel projectile (0.197 kg) onto an 8 mm
# Weldox 460E plate clamped at r = 40 mm, r-z, with cracks, at the speeds of table 6 and
# one cell size; crater-post --metrics plugging measures per run the residual velocity,
# the plug's mass and velocity, the outcome and the conservation errors
# (postprocess/metrics/plugging.hpp); pipelines/plugging/plugging.py writes table6.csv
# (the residual velocities against the experiment and the paper), the Recht-Ipson fits of
# ours and of the experiment (the ballistic limit) and the pictures.
# make plugging-mesh: the 298 m/s case at PLUGGING_MESH_LEVELS cell sizes, the residual
# velocity and the plug against cell size and wall time (mesh.csv, mesh.png).
# Variables:
#   PLUGGING_SPEEDS (m/s: 156 161 165 173 182 190 250 298), PLUGGING_CELL_MM (0.1, the
#   paper's mesh: about 0.8 h per speed on one core at 298 m/s, 1.5 h at 156 m/s, and 6-9 GB
#   of checkpoints each; SET='--set output.every="20 us"' halves the disk),
#   PLUGGING_MESH_LEVELS (mm: 0.5 0.25 0.1667 0.125 0.1, about 1.5 h on one core),
#   PLUGGING_MESH_SPEED (m/s, 298),
#   PLUGGING_TARGET_MM (plate thickness, 8; at most 30), PLUGGING_RADIUS_MM (the plate's and
#   the grid's outer radius, clamped there, 40; pipelines/plugging/README.md), PLUGGING_DIR
#   (runs/plugging),
#   SET (crater-pre overrides after the pipeline's own).
# The speeds are independent runs: make -j N plugging runs N of them at once (each on
# OMP_NUM_THREADS threads). Writes $(PLUGGING_DIR)/{table6.csv,summary.json,residual.png,
# history.png} and per speed v<speed>/ (checkpoints, solve_log.jsonl, its crater-post
# output in v<speed>/post/); make plugging-mesh writes $(PLUGGING_DIR)/mesh/.
PLUGGING_SCENE := pipelines/plugging/plugging.toml
PLUGGING_SPEEDS ?= 156 161 165 173 182 190 250 298
PLUGGING_CELL_MM ?= 0.1
PLUGGING_MESH_LEVELS ?= 0.5 0.25 0.1667 0.125 0.1
PLUGGING_MESH_SPEED ?= 298
PLUGGING_TARGET_MM ?= 8
PLUGGING_RADIUS_MM ?= 40
PLUGGING_DIR ?= $(RUNS)/plugging
PLUGGING_MESH_DIR := $(PLUGGING_DIR)/mesh

.PHONY: plugging plugging-mesh
plugging: $(PLUGGING_DIR)/table6.csv
plugging-mesh: $(PLUGGING_MESH_DIR)/mesh.csv

# The cell size, thickness, radius and SET of the speed runs, and the speed, thickness,
# radius and SET of the mesh runs: rewritten only when one of them changes, so that a
# change redoes the runs.
$(PLUGGING_DIR)/params.txt: FORCE
	@mkdir -p $(@D); printf '%s\n' '$(PLUGGING_CELL_MM) $(PLUGGING_TARGET_MM) $(PLUGGING_RADIUS_MM) $(subst ','\'',$(SET))' | cmp -s - $@ || \
	  printf '%s\n' '$(PLUGGING_CELL_MM) $(PLUGGING_TARGET_MM) $(PLUGGING_RADIUS_MM) $(subst ','\'',$(SET))' > $@
$(PLUGGING_MESH_DIR)/params.txt: FORCE
	@mkdir -p $(@D); printf '%s\n' '$(PLUGGING_MESH_SPEED) $(PLUGGING_TARGET_MM) $(PLUGGING_RADIUS_MM) $(subst ','\'',$(SET))' | cmp -s - $@ || \
	  printf '%s\n' '$(PLUGGING_MESH_SPEED) $(PLUGGING_TARGET_MM) $(PLUGGING_RADIUS_MM) $(subst ','\'',$(SET))' > $@

# Stage 1: a speed's initial checkpoint (v<speed in m/s>).
$(PLUGGING_DIR)/v%/0000.h5: $(PLUGGING_SCENE) pipelines/plugging/pre.sh $(PLUGGING_DIR)/params.txt
	@RADIUS_MM=$(PLUGGING_RADIUS_MM) bash pipelines/plugging/pre.sh $(BIN) $(@D) $(PLUGGING_CELL_MM) $* $(PLUGGING_TARGET_MM) $(SET)

# Stage 2: the run, restarted from its last checkpoint if interrupted.
$(PLUGGING_DIR)/v%/done: $(PLUGGING_DIR)/v%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

# Stage 3: crater-post per speed.
$(PLUGGING_DIR)/v%/post/summary.json: $(PLUGGING_DIR)/v%/done
	@$(BIN)/crater-post $(<D) -o $(@D) --case plugging --metrics plugging -q --no-plot

# Stage 4: table 6, the fits, the pictures.
$(PLUGGING_DIR)/table6.csv: $(foreach v,$(PLUGGING_SPEEDS),$(PLUGGING_DIR)/v$(v)/post/summary.json) \
    pipelines/plugging/plugging.py
	@$(PY) pipelines/plugging/plugging.py table $(PLUGGING_DIR) pipelines/plugging/table6_paper.csv \
	  $(foreach v,$(PLUGGING_SPEEDS),v$(v))

# The mesh study: the same stages per cell size (h<size in mm>) at one speed.
$(PLUGGING_MESH_DIR)/h%/0000.h5: $(PLUGGING_SCENE) pipelines/plugging/pre.sh $(PLUGGING_MESH_DIR)/params.txt
	@RADIUS_MM=$(PLUGGING_RADIUS_MM) bash pipelines/plugging/pre.sh $(BIN) $(@D) $* $(PLUGGING_MESH_SPEED) $(PLUGGING_TARGET_MM) $(SET)
$(PLUGGING_MESH_DIR)/h%/done: $(PLUGGING_MESH_DIR)/h%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@
$(PLUGGING_MESH_DIR)/summary.json: $(foreach h,$(PLUGGING_MESH_LEVELS),$(PLUGGING_MESH_DIR)/h$(h)/done)
	@$(BIN)/crater-post $(foreach h,$(PLUGGING_MESH_LEVELS),$(PLUGGING_MESH_DIR)/h$(h)) -o $(PLUGGING_MESH_DIR) \
	  --case plugging --metrics plugging -q --no-plot
$(PLUGGING_MESH_DIR)/mesh.csv: $(PLUGGING_MESH_DIR)/summary.json pipelines/plugging/plugging.py
	@$(PY) pipelines/plugging/plugging.py mesh $(PLUGGING_MESH_DIR) pipelines/plugging/table6_paper.csv
