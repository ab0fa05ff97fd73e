# make vortex-stages: the paper's reversed single vortex at 100^2 through pre -> solve ->
# post, with ParaView files of every 2 time units and the fronts plot.
VORTEX_STAGES_DIR := $(RUNS)/vortex-stages

.PHONY: vortex-stages
vortex-stages: stage-bin
	@$(MAKE) --no-print-directory $(VORTEX_STAGES_DIR)/summary.json

$(VORTEX_STAGES_DIR)/run/0000.h5: pipelines/vortex-stages/vortex.toml $(VORTEX_STAGES_DIR)/set.txt
	@$(BIN)/crater-pre $< -o $(@D) --force -q $(SET)

$(VORTEX_STAGES_DIR)/run/done: $(VORTEX_STAGES_DIR)/run/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); $(BIN)/crater-solve $$last -q && touch $@

$(VORTEX_STAGES_DIR)/summary.json: $(VORTEX_STAGES_DIR)/run/done
	@$(BIN)/crater-post $(VORTEX_STAGES_DIR)/run -o $(VORTEX_STAGES_DIR) --case vortex-stages
