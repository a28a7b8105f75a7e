# Thin wrapper over CMake, so that the README commands stay short.
#   make run      build the five commands (and the libraries they link; no
#                 tests, no benchmarks), then run the main job: the paper's
#                 Table 1 experiment with activation thresholds (outputs in
#                 out/table1_thresholds/)
#   make install  build, then install into PREFIX (default /usr/local): the
#                 commands, share/tfservo, the libraries and their CMake package
#   make test     build with the ViSP cross-checks required, run ctest
#   make bench    build and run the Google Benchmark suite, 5 repetitions,
#                 medians in build/bench.json, then the Python package's
#                 costs (tests/bench/bench_python.py; docs/performance.md)
#   make bench-ci a short run of every benchmark (what ctest's "bench" runs)
#   make bench-report  the 80,000-run strategies campaign (once, into
#                 build/bench-strategies/), then its report.html measured in
#                 headless Chromium (tests/bench/bench_report.py)
#   make test-sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build
#                 (float-cast-overflow included) of the libraries, commands and
#                 unit tests in build-sanitize/, then the unit tests and every
#                 ini/paper experiment once (tests/sanitize/run.sh)
#   make fuzz     the libFuzzer targets (INI text, controller inputs, URDF text), built
#                 with clang in build-fuzz/, run deterministically: each replays
#                 every file of its corpus (tests/fuzz/corpus/<target>/, every past
#                 finding, and the shipped files), then runs FUZZ_RUNS (100000)
#                 inputs from the random seed FUZZ_SEED (1): the same inputs on
#                 every run of a build, 1.5 min in all here (tests/fuzz/run.sh check)
#   make fuzz-explore  open-ended fuzzing, FUZZ_SECONDS (300) seconds per target
#                 from a random seed, what reaches new code kept in
#                 build-fuzz/corpus-<target>/; a finding is fixed and its input
#                 added to tests/fuzz/corpus/<target>/ (tests/fuzz/run.sh explore;
#                 docs/reliability.md)
#   make check    everything CI runs: test (the Python package's pytest
#                 suite included), test-sanitize and fuzz (the deterministic run)
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
# ccache (installed by install-deps) for every build: a rebuild, or CI's
# second configuration of the same sources, compiles only what changed.
CCACHE := $(shell command -v ccache 2>/dev/null)
ifneq ($(CCACHE),)
CMAKE_FLAGS += -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
# Paths inside the checkout hashed relative to it, so that another clone of
# the same sources (CI's, a second worktree) hits the same cache entries.
export CCACHE_BASEDIR ?= $(CURDIR)
endif
COMMANDS := tfservo-run tfservo-campaign tfservo-plot tfservo-target tfservo-gantry

PREFIX ?= /usr/local

.PHONY: all configure build run install test test-slow bench bench-report bench-ci test-sanitize fuzz-build fuzz \
	fuzz-explore check clean

all: build

configure:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# A build folder that `make run` configures first has the tests and
# benchmarks off (no GoogleTest, no Google Benchmark needed); the test and
# bench targets below turn them on.
run:
	test -f $(BUILD_DIR)/CMakeCache.txt || cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release \
		-DTFSERVO_BUILD_TESTS=OFF -DTFSERVO_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) --target $(COMMANDS) -j$(JOBS)
	$(BUILD_DIR)/apps/tfservo-run/tfservo-run ini/paper/table1_thresholds.ini --out out/table1_thresholds

install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

test test-slow bench bench-ci: CMAKE_FLAGS += -DTFSERVO_BUILD_TESTS=ON -DTFSERVO_BUILD_BENCHMARKS=ON

test: CMAKE_FLAGS += -DTFSERVO_REQUIRE_VISP=ON
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) -LE slow

test-slow: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) -L slow

BENCH_ARGS ?= --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

bench: build
	$(BUILD_DIR)/tests/bench/tfservo-bench $(BENCH_ARGS) \
		--benchmark_out=$(BUILD_DIR)/bench.json --benchmark_out_format=json
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 tests/bench/bench_python.py \
		--bench $(BUILD_DIR)/tests/bench/tfservo-bench --run $(BUILD_DIR)/apps/tfservo-run/tfservo-run

bench-report: build
	[ -f $(BUILD_DIR)/bench-strategies/report.html ] || $(BUILD_DIR)/apps/tfservo-campaign/tfservo-campaign \
		ini/campaigns/strategies.ini --out $(BUILD_DIR)/bench-strategies -j$(JOBS) --quiet
	/usr/bin/python3 tests/bench/bench_report.py $(BUILD_DIR)/bench-strategies \
		--campaign $(BUILD_DIR)/apps/tfservo-campaign/tfservo-campaign

bench-ci: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L bench

SANITIZE_DIR ?= build-sanitize
SANITIZERS := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
# -g1: line tables for the sanitizers' stack traces, without the full
# debug information that makes the build slower.
SANITIZE_FLAGS := -O1 -g1 -DNDEBUG -fno-omit-frame-pointer $(SANITIZERS)

# Only what the sanitized tests run (the unit tests, tfservo-run and what they
# need): no benchmarks, no ViSP cross-checks, no viewer, no package. ccache as
# in the main build (SANITIZE_CMAKE_FLAGS to add flags).
test-sanitize:
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release \
		"-DCMAKE_CXX_FLAGS_RELEASE=$(SANITIZE_FLAGS)" "-DCMAKE_C_FLAGS_RELEASE=$(SANITIZE_FLAGS)" \
		"-DCMAKE_EXE_LINKER_FLAGS=$(SANITIZERS)" -DTFSERVO_BUILD_TESTS=ON -DTFSERVO_BUILD_BENCHMARKS=OFF \
		-DCMAKE_DISABLE_FIND_PACKAGE_VISP=ON -DTFSERVO_BUILD_PYTHON=OFF $(CMAKE_FLAGS) $(SANITIZE_CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j$(JOBS) --target tfservo_unit_tests tfservo-run
	bash tests/sanitize/run.sh $(SANITIZE_DIR) $(JOBS)

FUZZ_DIR ?= build-fuzz
FUZZ_RUNS ?= 100000
FUZZ_SEED ?= 1
FUZZ_SECONDS ?= 300
FUZZ_CXX ?= clang++-14

fuzz-build:
	cmake -S tests/fuzz -B $(FUZZ_DIR) -DCMAKE_CXX_COMPILER=$(FUZZ_CXX)
	cmake --build $(FUZZ_DIR) -j$(JOBS)

fuzz: fuzz-build
	bash tests/fuzz/run.sh $(FUZZ_DIR) check $(FUZZ_RUNS) $(FUZZ_SEED)

fuzz-explore: fuzz-build
	bash tests/fuzz/run.sh $(FUZZ_DIR) explore $(FUZZ_SECONDS)

check: test test-sanitize fuzz

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
