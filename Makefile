# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The two commands of the README. Each installs what is missing, configures and builds.
#   make demo   the first demo scene (demos/scenes/tavern.json, on the models of ASSETS_DIR):
#               its expectations, then build/demo/tavern.glb (every character in one
#               animated file), tavern.csv and tavern.svg (a plot)
#   make demo-builtin  the older demo on the built-in character alone (writes build/demo/)
#   make test   build everything and run every test
#   make viewer the live viewer on SCENE (default: the tavern scene, or two built-in NPCs
#               talking without ASSETS_DIR); prints its URL
#   make fuzz   build the libFuzzer targets (Clang) in build-fuzz/ and run each for
#               FUZZ_SECONDS (default 60) on its corpus
#   make sanitize  every test under ASan+UBSan (build-asan/), the threaded ones under TSan
#                  (build-tsan/); scripts/sanitize.sh, docs/testing.md
#   make soak   the long soak: 200 characters x 1000 s, then 8 characters x 24 h simulated,
#               1 thread vs 2 compared bit for bit, no channel stuck, the day's first and
#               last hour alike, each run replayed bit for bit (docs/testing.md, "Soak")
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
# Third-party test models beside the project (shared/assets); tests skip without them.
ASSETS_DIR ?= $(abspath $(wildcard ../shared/assets))

FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
# FUZZ_RUNS=N: N inputs per target with a fixed seed instead (CI's reproducible smoke).
FUZZ_RUNS ?=

.PHONY: demo demo-builtin test viewer build-viewer build-demo build-test bench fuzz sanitize soak build-soak clean

DEMO_SCENE ?= demos/scenes/tavern.json
DEMO_DIR = $(BUILD_DIR)/demo
DEMO_NAME = $(basename $(notdir $(DEMO_SCENE)))
ENLIVEN = $(BUILD_DIR)/bridge/enliven
# What the plot shows of the tavern: the barkeep's lids, the patrons' gaze on each other and
# their turns, the soldier's pain index, the nervous one's eyes, the drinker's head.
DEMO_COLUMNS ?= barkeep.eyelid_closure,patron_a.gaze_target_error_deg,patron_b.gaze_target_error_deg,patron_a.input.conversation,patron_b.input.conversation,soldier.pspi,nervous.eye_yaw_deg[left],drinker.head_yaw_deg,server.eyelid_closure

demo: build-demo
	@test -n "$(ASSETS_DIR)" || { echo "make demo: the scenes use the third-party models of ../shared/assets;" \
	  "give ASSETS_DIR=<folder> (or run make demo-builtin for the built-in character alone)" >&2; exit 1; }
	mkdir -p $(DEMO_DIR)
	$(ENLIVEN) scenario $(DEMO_SCENE) --assets "$(ASSETS_DIR)"
	$(ENLIVEN) bake --scenario $(DEMO_SCENE) --assets "$(ASSETS_DIR)" -o $(DEMO_DIR)/$(DEMO_NAME).glb
	$(ENLIVEN) trace $(DEMO_SCENE) --assets "$(ASSETS_DIR)" -o $(DEMO_DIR)/$(DEMO_NAME).csv \
	  --columns '$(DEMO_COLUMNS)' --plot $(DEMO_DIR)/$(DEMO_NAME).svg

demo-builtin: build-demo
	$(BUILD_DIR)/demos/enliven_demo --out-dir $(BUILD_DIR)/demo

test: build-test
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The live viewer (docs/watch_it.md): the scene's characters computed live by Enliven,
# shown by a three.js page at the URL it prints. PORT=0 picks a free port.
# The first demo scene on the real models when they are there, else two built-in NPCs.
SCENE ?= $(if $(ASSETS_DIR),demos/scenes/tavern.json,tests/scenarios/two_npcs_talking.json)
PORT ?= 8765
viewer: build-viewer
	$(BUILD_DIR)/demos/viewer/enliven_viewer $(SCENE) --assets "$(ASSETS_DIR)" --port $(PORT)

build-viewer:
	BUILD_DIR=$(BUILD_DIR) scripts/install-deps.sh viewer
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DENLIVEN_ASSETS_DIR="$(ASSETS_DIR)"
	cmake --build $(BUILD_DIR) --target enliven_viewer -j $(JOBS)

bench: build-test
	$(BUILD_DIR)/tests/benchmarks/update_benchmark

build-demo:
	BUILD_DIR=$(BUILD_DIR) scripts/install-deps.sh runtime
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DENLIVEN_BUILD_TESTS=OFF -DENLIVEN_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD_DIR) --target enliven_demo enliven_cli -j $(JOBS)

build-test:
	BUILD_DIR=$(BUILD_DIR) scripts/install-deps.sh test
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DENLIVEN_BUILD_TESTS=ON \
	  -DENLIVEN_BUILD_BENCHMARKS=ON -DENLIVEN_ASSETS_DIR="$(ASSETS_DIR)"
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The real rigs of ASSETS_DIR join the built-in one when that folder exists. Both parts run
# at 60 fps; measured times are in docs/testing.md.
SOAK_ASSETS = $(if $(ASSETS_DIR),--assets "$(ASSETS_DIR)")
soak: build-soak
	$(BUILD_DIR)/tests/enliven_soak --characters 200 --seconds 1000 --fps 60 --replay $(SOAK_ASSETS)
	$(BUILD_DIR)/tests/enliven_soak --characters 8 --seconds 86400 --fps 60 --replay $(SOAK_ASSETS)

build-soak:
	BUILD_DIR=$(BUILD_DIR) scripts/install-deps.sh test
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DENLIVEN_BUILD_TESTS=ON \
	  -DENLIVEN_ASSETS_DIR="$(ASSETS_DIR)"
	cmake --build $(BUILD_DIR) --target enliven_soak -j $(JOBS)

fuzz:
	BUILD_DIR=$(FUZZ_BUILD_DIR) FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_RUNS=$(FUZZ_RUNS) ASSETS_DIR="$(ASSETS_DIR)" \
	  JOBS=$(JOBS) scripts/fuzz-smoke.sh

sanitize:
	BUILD_DIR=$(BUILD_DIR) JOBS=$(JOBS) ENLIVEN_ASSETS_DIR="$(ASSETS_DIR)" scripts/sanitize.sh

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_BUILD_DIR) build-asan build-tsan
