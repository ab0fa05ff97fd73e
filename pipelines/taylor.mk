# make taylor: OFHC copper cylinders on a rigid wall (pipelines/multimaterial/taylor.toml),
# case A (Johnson & Cook 1983: 25.4 mm x 7.62 mm, 190 m/s) and case B (Wilkins & Guinan
# 1973: 23.47 mm x 7.62 mm, 210 m/s, T0 = 298 K), each at three resolutions, stage by
# stage; crater-post --metrics taylor measures (final_length_mm, footprint_diameter_mm,
# outlines CSV, budgets, convergence; the experiments in taylor-{A,B}.toml) and
# pipelines/multimaterial/taylor.py draws: runs/taylor/{A,B}/{summary.json,outline_*.csv,
# budget.csv,*.png,paraview/} and runs/taylor/summary.json (both cases).
# make taylor-coarse: case A at the coarsest level only (about 20-60 s), with ParaView files
# and plots in runs/taylor-coarse/ (the default pipeline of make run).
TAYLOR_SCENE := pipelines/multimaterial/taylor.toml
TAYLOR_DIR := $(RUNS)/taylor
TAYLOR_LEVELS := 40 80 160

.PHONY: taylor taylor-coarse
taylor: $(TAYLOR_DIR)/summary.json
taylor-coarse: $(RUNS)/taylor-coarse/summary.json

# Stage 1: the initial checkpoint of a case and level: the scene with N radial cells over
# 10 mm, 2.6 N axial over 26 mm; case B also with its length, speed and T0; then $(SET).
TAYLOR_CASE_B := --set 'body.cylinder.length="23.47 mm"' --set 'body.cylinder.velocity[1]="-210 m/s"' \
  --set body.cylinder.temperature=298.0
$(TAYLOR_DIR)/A/n%/0000.h5: $(TAYLOR_SCENE) $(TAYLOR_DIR)/set.txt
	@$(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[$*, $$(( $* * 26 / 10 ))]" $(SET)
$(TAYLOR_DIR)/B/n%/0000.h5: $(TAYLOR_SCENE) $(TAYLOR_DIR)/set.txt
	@$(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[$*, $$(( $* * 26 / 10 ))]" $(TAYLOR_CASE_B) $(SET)

$(TAYLOR_DIR)/%/done: $(TAYLOR_DIR)/%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

$(TAYLOR_DIR)/%/summary.json: $(foreach n,$(TAYLOR_LEVELS),$(TAYLOR_DIR)/%/n$(n)/done)
	@$(BIN)/crater-post $(foreach n,$(TAYLOR_LEVELS),$(@D)/n$(n)) -o $(@D) --case taylor --metrics taylor \
	  --reference pipelines/multimaterial/taylor-$*.toml -q
	@$(PY) pipelines/multimaterial/taylor.py $(@D)

$(TAYLOR_DIR)/summary.json: $(TAYLOR_DIR)/A/summary.json $(TAYLOR_DIR)/B/summary.json
	@$(PY) -c "import json,sys; a,b=[json.load(open(p)) for p in sys.argv[1:3]]; \
	  json.dump({'case':'taylor','levels':a['levels'],'cases':{'A':a,'B':b},'reference':a['reference']},open(sys.argv[3],'w'),indent=2)" \
	  $(TAYLOR_DIR)/A/summary.json $(TAYLOR_DIR)/B/summary.json $@
	@echo "taylor: $@"

# The coarse case A, for make run: ParaView files (runs/taylor-coarse/paraview/taylor-coarse.pvd),
# the outline and budget plots, the figures of case A.
$(RUNS)/taylor-coarse/n40/0000.h5: $(TAYLOR_SCENE) $(RUNS)/taylor-coarse/set.txt
	@$(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[40, 104]" $(SET)
$(RUNS)/taylor-coarse/n40/done: $(RUNS)/taylor-coarse/n40/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@
$(RUNS)/taylor-coarse/summary.json: $(RUNS)/taylor-coarse/n40/done
	@$(BIN)/crater-post $(RUNS)/taylor-coarse/n40 -o $(RUNS)/taylor-coarse --case taylor-coarse --metrics taylor \
	  --reference pipelines/multimaterial/taylor-A.toml -q
	@$(PY) pipelines/multimaterial/taylor.py $(RUNS)/taylor-coarse
