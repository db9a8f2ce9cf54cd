# Thin front end to CMake. The README's two commands: `make run` and `make test`.
BUILD    ?= build
BUILD_DEBUG ?= build-debug
JOBS     ?= $(shell nproc)
DECK     ?= examples/table2-run.toml
CMAKE_FLAGS ?=
STAMP    := $(BUILD)/.deps-ok

.PHONY: all deps build run test test-debug verify figures bench clean docs-deck-reference

all: build

# Install the Debian packages of deps/debian-packages.txt that are missing.
deps:
	@scripts/deps.sh

%/.deps-ok: deps/debian-packages.txt
	@scripts/deps.sh --check 2>/dev/null || scripts/deps.sh
	@mkdir -p $(@D) && touch $@

$(BUILD)/build.ninja: $(STAMP) CMakeLists.txt
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

build: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# Build, then run the default problem into build/run/: the paper's Table II (copper at
# 2 km/s on the reacting gas, coupled, 200 cells), with a PNG of its profiles against the
# exact solution and the L1 errors printed. Another deck: make run DECK=path.toml.
run: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target $(RUN_TARGETS)
	$(BUILD)/cesf run $(DECK) --out $(BUILD)/run
	@if [ "$(DECK)" = "examples/table2-run.toml" ]; then \
	  /usr/bin/python3 scripts/table2_report.py $(BUILD) $(BUILD)/run $(DECK); fi

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The debug build in $(BUILD_DEBUG)/: AddressSanitizer, UndefinedBehaviorSanitizer and
# the CESF_DEBUG checks (bounds-checked ArrayView and FArray, CESF_ASSERT; no benchmarks),
# then every test but the quick verification sets, which take over 20 minutes under the
# sanitizers and run the numerics the unit tests cover. DEBUG_OPT: the optimization
# level (-O1 builds and tests faster than -Og). DEBUG_TESTS: ctest's test selection.
DEBUG_OPT   ?= -O1
DEBUG_TESTS ?= -E '^verify_quick_'
$(BUILD_DEBUG)/build.ninja: $(BUILD_DEBUG)/.deps-ok CMakeLists.txt
	cmake -S . -B $(BUILD_DEBUG) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCESF_SANITIZE=ON -DCESF_BUILD_BENCH=OFF \
	  "-DCMAKE_CXX_FLAGS_DEBUG=-g1 $(DEBUG_OPT)" "-DCMAKE_C_FLAGS_DEBUG=-g1 $(DEBUG_OPT)" $(CMAKE_FLAGS)

test-debug: $(BUILD_DEBUG)/build.ninja
	cmake --build $(BUILD_DEBUG) -j $(JOBS)
	cd $(BUILD_DEBUG) && ctest --output-on-failure -j $(JOBS) $(DEBUG_TESTS)

# Run every registered verification problem's full set; report in $(BUILD)/verify/.
# VERIFY_ARGS passes options through, e.g. VERIFY_ARGS="--only shock-tubes" or "--quick".
# Builds only the two executables it runs (cesf, cesf-exact), not the tests and benchmarks.
# VERIFY_ARGS="--compare fluid.riemann_solver=hllc,colella-glaz,rusanov" compares schemes.
VERIFY_ARGS ?=
RUN_TARGETS := cesf cesf-exact
verify: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target $(RUN_TARGETS)
	/usr/bin/python3 convergence/verify.py --build $(BUILD) --jobs $(JOBS) $(VERIFY_ARGS)

# Regenerate the figures of paper_figures/ into $(BUILD)/figures/: every script whose
# inputs (binaries, script, decks) changed since its last run; the others are reused.
figures: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target $(RUN_TARGETS)
	/usr/bin/python3 scripts/figures.py $(BUILD) $(BUILD)/figures

bench: build
	@mkdir -p $(BUILD)/bench
	$(BUILD)/bench/cesf_bench --benchmark_out=$(BUILD)/bench/results.json --benchmark_out_format=json

# Regenerate docs/deck-reference.md from the schema compiled into cesf.
docs-deck-reference: build
	$(BUILD)/cesf deck-reference > docs/deck-reference.md.tmp && mv docs/deck-reference.md.tmp docs/deck-reference.md

clean:
	rm -rf $(BUILD)
