# make translate: a disk carried across the grid by a uniform velocity and back, at three
# resolutions, pre -> solve -> post stage by stage. Each stage's product is a file, so an
# interrupted run resumes: solve restarts from the last checkpoint it wrote.
TRANSLATE_SCENE := pipelines/translate/translate.toml
TRANSLATE_DIR := $(RUNS)/translate
TRANSLATE_LEVELS := 50 100 200

.PHONY: translate
translate: stage-bin
	@$(MAKE) --no-print-directory $(TRANSLATE_DIR)/summary.json

# Stage 1: the initial checkpoint of a level (the base scene with its cell count replaced,
# then $(SET)).
$(TRANSLATE_DIR)/n%/0000.h5: $(TRANSLATE_SCENE) $(TRANSLATE_DIR)/set.txt
	@$(BIN)/crater-pre $< -o $(@D) --force -q --set "grid.cells=[$*, $*]" $(SET)

# Stage 2: solve to the end time, resuming from the newest checkpoint if interrupted.
$(TRANSLATE_DIR)/n%/done: $(TRANSLATE_DIR)/n%/0000.h5
	@last=$$(ls $(@D)/[0-9]*.h5 | sort | tail -n 1); \
	  $(BIN)/crater-solve $$last -q && touch $@

# Stage 3: post-processing of all levels.
$(TRANSLATE_DIR)/summary.json: $(foreach n,$(TRANSLATE_LEVELS),$(TRANSLATE_DIR)/n$(n)/done)
	@$(BIN)/crater-post $(foreach n,$(TRANSLATE_LEVELS),$(TRANSLATE_DIR)/n$(n)) -o $(TRANSLATE_DIR) --case translate
