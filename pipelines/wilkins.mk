# make wilkins: aluminium flyer plate on aluminium at 800 m/s (Wilkins 1964), two parts:
#  1. the symmetric impact (a 400 m/s piston on one plate, crater-solids-verify, no free
#     faces): the clean check of the two-wave plateaus, in runs/wilkins/piston/;
#  2. free faces, stage by stage in multimaterial mode (pipelines/solids/wilkins-free.toml:
#     crater-pre -> crater-solve -> crater-post), 5 mm flyer, 10 mm target, at three
#     resolutions along z: wave speeds, plateaus and HEL against the exact two-wave
#     solution, the arrival of the release from the flyer's free face, the target's rear
#     free-surface velocity (pull-back), measured by crater-post --metrics wilkins-free;
#     pipelines/solids/wilkins_free.py adds the symmetric-piston levels and draws.
# Writes runs/wilkins/{summary.json,profile.csv,free_surface.csv,*.png,paraview/}.
WILKINS_SCENE := pipelines/solids/wilkins-free.toml
WILKINS_DIR := $(RUNS)/wilkins
WILKINS_LEVELS := 240 480 960

.PHONY: wilkins wilkins-piston
wilkins: $(WILKINS_DIR)/summary.json

wilkins-piston: solids-bin
	@$(PY) $(SOLIDS_PY)/run_case.py --bin $(BIN) --case wilkins --out $(WILKINS_DIR)/piston

$(WILKINS_DIR)/piston/summary.json: | solids-bin
	@$(PY) $(SOLIDS_PY)/run_case.py --bin $(BIN) --case wilkins --out $(WILKINS_DIR)/piston

# Stage 1: a level's initial checkpoint: N cells along z (24 mm), a strip 4 cells wide
# (the radial extent of the grid and of both bodies, 0.2 mm at N = 480); then $(SET).
$(WILKINS_DIR)/n%/0000.h5: $(WILKINS_SCENE) $(WILKINS_DIR)/set.txt
	@r="\"$$(awk "BEGIN{printf \"%.9g\", 96.0/$*}") mm\""; \
	  $(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[4, $*]" --set "grid.upper[0]=$$r" \
	    --set "body.target.upper[0]=$$r" --set "body.flyer.upper[0]=$$r" $(SET)

$(WILKINS_DIR)/n%/done: $(WILKINS_DIR)/n%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

$(WILKINS_DIR)/exact.json: $(WILKINS_SCENE) $(WILKINS_DIR)/set.txt
	@$(BIN)/crater-impact-exact $< $(SET) > $@

$(WILKINS_DIR)/summary.json: $(foreach n,$(WILKINS_LEVELS),$(WILKINS_DIR)/n$(n)/done) $(WILKINS_DIR)/exact.json $(WILKINS_DIR)/piston/summary.json
	@$(BIN)/crater-post $(foreach n,$(WILKINS_LEVELS),$(WILKINS_DIR)/n$(n)) -o $(WILKINS_DIR) --case wilkins \
	  --metrics wilkins-free --reference $(SOLIDS_PY)/wilkins-free-notes.toml -q --no-plot
	@$(PY) $(SOLIDS_PY)/wilkins_free.py --piston $(WILKINS_DIR)/piston/summary.json $(WILKINS_DIR)
