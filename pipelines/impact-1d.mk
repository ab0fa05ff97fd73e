# make impact-1d: a copper flyer on an aluminium target at 500 m/s, 1D strain along z in
# r-z (pipelines/multimaterial/impact-1d.toml), at three resolutions, stage by stage:
# interface stress and velocity plateaus against the exact two-wave impedance match
# (crater-impact-exact), the separation after the release returns, the mass and energy
# budgets, measured by crater-post --metrics impact-1d (the exact solution from the scene;
# crater-impact-exact prints the same as exact.json) and drawn by
# pipelines/multimaterial/impact_1d.py. Writes runs/impact-1d/{summary.json,profile.csv,
# budget.csv,*.png,paraview/}.
IMPACT1D_SCENE := pipelines/multimaterial/impact-1d.toml
IMPACT1D_DIR := $(RUNS)/impact-1d
IMPACT1D_LEVELS := 240 480 960

.PHONY: impact-1d
impact-1d: $(IMPACT1D_DIR)/summary.json

# Stage 1: a level's initial checkpoint: N cells along z (24 mm), a strip 4 cells wide
# (the radial extent of the grid and of both bodies, 0.2 mm at N = 480); then $(SET).
$(IMPACT1D_DIR)/n%/0000.h5: $(IMPACT1D_SCENE) $(IMPACT1D_DIR)/set.txt
	@r="\"$$(awk "BEGIN{printf \"%.9g\", 96.0/$*}") mm\""; \
	  $(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[4, $*]" --set "grid.upper[0]=$$r" \
	    --set "body.target.upper[0]=$$r" --set "body.flyer.upper[0]=$$r" $(SET)

$(IMPACT1D_DIR)/n%/done: $(IMPACT1D_DIR)/n%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

$(IMPACT1D_DIR)/exact.json: $(IMPACT1D_SCENE) $(IMPACT1D_DIR)/set.txt
	@$(BIN)/crater-impact-exact $< $(SET) > $@

$(IMPACT1D_DIR)/summary.json: $(foreach n,$(IMPACT1D_LEVELS),$(IMPACT1D_DIR)/n$(n)/done) $(IMPACT1D_DIR)/exact.json
	@$(BIN)/crater-post $(foreach n,$(IMPACT1D_LEVELS),$(IMPACT1D_DIR)/n$(n)) -o $(IMPACT1D_DIR) --case impact-1d \
	  --metrics impact-1d -q --no-plot
	@$(PY) pipelines/multimaterial/impact_1d.py $(IMPACT1D_DIR)
