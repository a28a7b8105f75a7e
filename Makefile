# Thin wrapper over CMake, so that the README commands stay short.
#   make run      build, then run the main job: the paper's Table 1 experiment
#                 with activation thresholds (outputs in out/table1_thresholds/)
#   make test     build with the ViSP cross-checks required, run ctest
#   make bench    build and run the Google Benchmark suite, 5 repetitions,
#                 medians in build/bench.json (docs/performance.md)
#   make bench-ci a short run of every benchmark (what ctest's "bench" runs)
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: all configure build run test test-slow bench bench-ci clean

all: build

configure:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

run: build
	$(BUILD_DIR)/apps/tfservo-run/tfservo-run ini/paper/table1_thresholds.ini --out out/table1_thresholds

test: CMAKE_FLAGS += -DTFSERVO_REQUIRE_VISP=ON
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) -LE slow

test-slow: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) -L slow

BENCH_ARGS ?= --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

bench: build
	$(BUILD_DIR)/tests/bench/tfservo-bench $(BENCH_ARGS) \
		--benchmark_out=$(BUILD_DIR)/bench.json --benchmark_out_format=json

bench-ci: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L bench

clean:
	rm -rf $(BUILD_DIR)
