# Thin wrapper over CMake, so that the README commands stay short.
#   make run      build tfservo-run alone (and the libraries it links), then
#                 run the main job: the paper's Table 1 experiment with
#                 activation thresholds (outputs in out/table1_thresholds/)
#   make install  build, then install into PREFIX (default /usr/local): the
#                 commands, share/tfservo, the libraries and their CMake package
#   make test     build with the ViSP cross-checks required, run ctest
#   make bench    build and run the Google Benchmark suite, 5 repetitions,
#                 medians in build/bench.json (docs/performance.md)
#   make bench-ci a short run of every benchmark (what ctest's "bench" runs)
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

PREFIX ?= /usr/local

.PHONY: all configure build run install test test-slow bench bench-ci clean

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
	cmake --build $(BUILD_DIR) --target tfservo-run -j$(JOBS)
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

bench-ci: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L bench

clean:
	rm -rf $(BUILD_DIR)
