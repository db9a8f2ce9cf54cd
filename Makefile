# Thin front end to CMake. The README's two commands: `make run` and `make test`.
BUILD    ?= build
JOBS     ?= $(shell nproc)
DECK     ?= examples/advection-2d.toml
CMAKE_FLAGS ?=
STAMP    := $(BUILD)/.deps-ok

.PHONY: all deps build run test verify figures bench clean docs-deck-reference

all: build

# Install the Debian packages of deps/debian-packages.txt that are missing.
deps:
	@scripts/deps.sh

$(STAMP): deps/debian-packages.txt
	@scripts/deps.sh --check 2>/dev/null || scripts/deps.sh
	@mkdir -p $(BUILD) && touch $@

$(BUILD)/build.ninja: $(STAMP) CMakeLists.txt
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

build: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# Build, then run the default scene (a 2D scalar advection) into build/run/.
run: build
	$(BUILD)/cesf run $(DECK) --out $(BUILD)/run

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Run every registered verification problem's full set; report in $(BUILD)/verify/.
# VERIFY_ARGS passes options through, e.g. VERIFY_ARGS="--only shock-tubes" or "--quick".
VERIFY_ARGS ?=
verify: build
	/usr/bin/python3 convergence/verify.py --build $(BUILD) --jobs $(JOBS) $(VERIFY_ARGS)

# Regenerate the figures of paper_figures/ (every script there) into $(BUILD)/figures/.
figures: build
	@for s in paper_figures/*.sh; do echo "figures: $$s"; $$s $(BUILD) $(BUILD)/figures || exit 1; done

bench: build
	@mkdir -p $(BUILD)/bench
	$(BUILD)/bench/cesf_bench --benchmark_out=$(BUILD)/bench/results.json --benchmark_out_format=json

# Regenerate docs/deck-reference.md from the schema compiled into cesf.
docs-deck-reference: build
	$(BUILD)/cesf deck-reference > docs/deck-reference.md.tmp && mv docs/deck-reference.md.tmp docs/deck-reference.md

clean:
	rm -rf $(BUILD)
