# make crack-2d: a crack that must curve. A short Al 1100 flyer strikes a wider Al 1100
# plate, planar x-y, the plate's void growth and crack growth on
# (pipelines/crack-2d/crack-2d.toml says why this case). Stage by stage at CRACK2D_LEVELS
# cells per mm (10: 2.4 s, 20: 15 s on two threads, pipelines/crack-2d/README.md); crater-post writes the cracks (cracks.csv,
# crack_summary.csv, metrics.cracks, metrics.fragments) and pipelines/crack-2d/crack_2d.py
# draws the crack paths over the bodies' outlines at several times. Variables:
# CRACK2D_LEVELS (cells per mm: 10), CRACK2D_DIR (runs/crack-2d), SET (crater-pre
# overrides after the pipeline's own).
# Writes $(CRACK2D_DIR)/{summary.json,summary.md,paths.png,paths_c<n>.png} and per level
# c<n>/ (checkpoints) and c<n>/post/ (crater-post's files, ParaView's .pvd).
CRACK2D_SCENE := pipelines/crack-2d/crack-2d.toml
CRACK2D_LEVELS ?= 10
CRACK2D_DIR ?= $(RUNS)/crack-2d

.PHONY: crack-2d
crack-2d: $(CRACK2D_DIR)/summary.json

# SET of the runs: rewritten only when it changes, so that a change redoes the runs.
$(CRACK2D_DIR)/set.txt: FORCE
	@mkdir -p $(@D); printf '%s\n' '$(subst ','\'',$(SET))' | cmp -s - $@ || \
	  printf '%s\n' '$(subst ','\'',$(SET))' > $@

# The levels: rewritten only when they change; the pictures' stage depends on it, so that
# a level added later is run (the levels' files are intermediate, .SECONDARY, and a missing
# one alone would not be remade).
$(CRACK2D_DIR)/levels.txt: FORCE
	@mkdir -p $(@D); echo '$(CRACK2D_LEVELS)' | cmp -s - $@ || echo '$(CRACK2D_LEVELS)' > $@

# Stage 1: a level's initial checkpoint (c<cells per mm>).
$(CRACK2D_DIR)/c%/0000.h5: $(CRACK2D_SCENE) $(CRACK2D_DIR)/set.txt
	@bash pipelines/crack-2d/pre.sh $(BIN) $(@D) $* $(SET)

# Stage 2: the run, restarted from its last checkpoint if interrupted.
$(CRACK2D_DIR)/c%/done: $(CRACK2D_DIR)/c%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

# Stage 3: crater-post per level (its cracks.csv is the finest level's, so one each).
$(CRACK2D_DIR)/c%/post/summary.json: $(CRACK2D_DIR)/c%/done
	@$(BIN)/crater-post $(<D) -o $(@D) --case crack-2d -q --no-plot

# Stage 4: the pictures and the summary.
$(CRACK2D_DIR)/summary.json: $(foreach n,$(CRACK2D_LEVELS),$(CRACK2D_DIR)/c$(n)/post/summary.json) \
  pipelines/crack-2d/crack_2d.py $(CRACK2D_DIR)/levels.txt
	@$(PY) pipelines/crack-2d/crack_2d.py --mirror-x0 $(CRACK2D_DIR) $(CRACK2D_LEVELS)
