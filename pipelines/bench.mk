# make bench: the solver's cost figures in one run (bench/run_bench.py): bench-cese
# (throughput, share of the bandwidth bound), bench-solids (each solid state against the
# Euler gas), the multimaterial Taylor cylinder 80 x 208 and the plugging sketch
# (bench/scenes/plugging.toml) on 1 and 2 threads with their stage shares, the sketch at
# 0.1 mm projected to 100 us, and the cost per material cell of a small body and one that
# fills the grid. Writes runs/bench/summary.json. BASELINE_BIN=<other build>/bin repeats
# the multimaterial runs with that build in the same run; BENCH_ARGS passes options
# (--steps N, --fine-steps N, --threads 1,2). Not part of make test: several minutes.
BASELINE_BIN ?=
BENCH_ARGS ?=

.PHONY: bench
bench: stage-bin
	@cmake --build $(BUILD) -j $(JOBS) --target bench-cese bench-solids > /dev/null
	@$(PY) bench/run_bench.py --bin $(BIN) --out $(RUNS)/bench \
	  $(if $(BASELINE_BIN),--baseline-bin $(BASELINE_BIN)) $(BENCH_ARGS)
