# Thin wrapper around CMake. Every target runs the setup first (a no-op when all is installed).
JOBS      ?= 2
BUILD_DIR ?= build
CMAKE_ARGS ?=
export CCACHE_DIR ?= $(HOME)/.cache/ccache

.PHONY: setup setup-bench configure build test demo bench compare clean

setup:
	@bash scripts/setup.sh base

setup-bench:
	@bash scripts/setup.sh bench

configure: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) > $(BUILD_DIR).configure.log 2>&1 || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 900

demo: build
	@bash scripts/demo.sh $(BUILD_DIR)

bench: setup-bench configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target nvd-bench
	@bash bench/run_all.sh $(BUILD_DIR)

compare: build
	@bash bench/compare.sh $(BUILD_DIR)

clean:
	@rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
