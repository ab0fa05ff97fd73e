# make energy-probe: the energy error of the multimaterial interfaces (pipelines/energy-probe):
# an effectively elastic copper rod at 20 m/s on a rigid wall, r-z and planar free
# surfaces and, in r-z, the rod sliding in a close-fitting tube; 20x52, 40x104 and 80x208,
# each with the lateral surface at four offsets from the grid, 30 us. Writes
# runs/energy-probe/summary.json, levels.csv and summary.txt (mean, smallest and largest
# energy change per resolution; the tube's axial momentum). About 7 minutes on 2 cores.
ENERGY_PROBE_DIR := $(RUNS)/energy-probe

.PHONY: energy-probe
energy-probe: stage-bin
	@$(PY) pipelines/energy-probe/sweep.py --bin $(BIN) --out $(ENERGY_PROBE_DIR) $(SET)
