# Thin wrapper over CMake. `make demo` and `make test` do all set-up on a fresh
# Debian machine (dependencies through apt-get, configure, build) and then run.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build demo test asan install-test bench robustness fuzz study-example fragility-example bench-study bench-process clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the paper's two-building example (Table 1, plots) into out/liolios.
demo: build
	./$(BUILD)/bin/abut example liolios --out out/liolios

# The whole test suite.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (Debug build).
# -O1 keeps Eigen-heavy tests fast enough, -g1 (line tables) is all the reports
# need and compiles 1.4x faster than -g; the apps and their tests are left out, and so
# are the long numerical sweeps that `make test` runs in release (the robustness subset,
# the impact laws' calibration tables and velocity scans: 2 of the 4 minutes of the
# sanitized tests, no code path the other sanitized tests do not take).
ASAN_EXCLUDE = RobustnessMatrix|Calibration\.|RestitutionIsIndependentOfTheImpactVelocity
asan:
	@$(MAKE) --no-print-directory test BUILD=build-asan CMAKE_FLAGS="-DABUT_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG='-g1 -O1' -DABUT_BUILD_APPS=OFF" CTEST_ARGS="-E '$(ASAN_EXCLUDE)'"

# Installs into a temporary prefix and builds the out-of-tree model script against it.
install-test: build
	bash scripts/install-test.sh $(BUILD)

# The full robustness grid of the LCP fallback chain (scenes x step control x
# integrator x solver x dt x gap x f x fracture memory x record; long).
robustness: build
	ABUT_ROBUSTNESS_FULL=1 ./$(BUILD)/tests/lib/test_lib --gtest_filter='RobustnessMatrix.*'

# A long fuzz campaign over abut's inputs (tests/fuzz/abut_fuzz.cpp): 10000 seeded
# mutants of the shipped scenes, records and LCP files; failing inputs are saved
# in out/fuzz-failures/ (candidates for tests/fuzz/corpus/). FUZZ_SEED, FUZZ_RUNS.
FUZZ_SEED ?= 1
FUZZ_RUNS ?= 10000
fuzz: build
	./$(BUILD)/bin/abut_fuzz --seed $(FUZZ_SEED) --runs $(FUZZ_RUNS) --save out/fuzz-failures

# The shipped example study: the paper's buildings x the four records of
# ../shared/ground-motions x two scale factors x five gaps (40 runs) into
# out/study-example (study.sqlite, runs.csv) and a plot of the peak base shears
# against the gap, a line per record and scale.
study-example: build
	./$(BUILD)/bin/abut study studies/liolios-gaps-records.json --out out/study-example
	./$(BUILD)/bin/abut study plot out/study-example --y A.Hx,B.Hx,A.Mz,B.Mz --x gap

# The fragility example (docs/earthquake-engineering.md): the paper's buildings under
# the four records scaled to Sa(T1 of A) = 1 ... 8 m/s^2 at gaps 0 and 20 mm (80 runs),
# and the IDA fragility of a pair penetration of 3 mm for each gap, with its plots.
fragility-example: build
	./$(BUILD)/bin/abut study studies/liolios-fragility.json --out out/fragility-example
	for gap in 0 0.02; do ./$(BUILD)/bin/abut fragility out/fragility-example --measure "J-J y=36.75.penetration" \
	  --limit 0.003 --intensity sa --record record --method ida --where gap=$$gap --out out/fragility-example/ida-gap-$$gap || exit 1; done

# A study's per-run overhead and parallel efficiency (docs/benchmarks.md "Studies"):
# 200 runs of the paper scene on 1, 2 and 4 threads and, when built with MPI,
# mpirun -np 1, 2, 4 (the table printed by scripts/bench-study.sh).
bench-study: build
	bash scripts/bench-study.sh $(BUILD)

# Whole-process times and instruction counts of small runs (start-up, parsing, output).
bench-process: build
	python3 scripts/bench-process.py $(BUILD)

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target abut_bench lcp_gbench study_gbench
	./$(BUILD)/bin/abut_bench
	./$(BUILD)/bin/lcp_gbench --benchmark_min_time=0.05
	./$(BUILD)/bin/study_gbench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

clean:
	rm -rf build build-asan out
