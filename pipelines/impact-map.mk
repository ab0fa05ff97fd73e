# make impact-map: a sphere on a plate (pipelines/impact-map/sphere-plate.toml, r-z): an
# al1100 sphere and a soda-lime glass sphere (JH-2, polynomial EOS) on an al1100 plate, at
# 0.1 to 12 km/s and CFL 0.3 to 0.9, 0.4 mm cells, 2 us: which runs finish, the exit code
# and failure line of those that stop, the conservation error of each (crater-post's
# metrics.conservation) and the positivity fallbacks used. Writes runs/impact-map/{map.csv,map.png,summary.json}.
# $(SET) goes to every run's crater-pre after the map's own overrides.
IMPACT_MAP_DIR := $(RUNS)/impact-map

.PHONY: impact-map
impact-map: stage-bin
	@$(PY) pipelines/impact-map/map.py --bin $(BIN) --out $(IMPACT_MAP_DIR) --jobs $(JOBS) $(SET)
