# Thin wrapper: Debian packages, configure, build, test, demo. See README.md.
BUILD_DIR ?= build
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
DEMO_DESIGN ?= examples/wrist-rehab.yaml
MSA := $(BUILD_DIR)/bin/msa-stiffness

.PHONY: all deps configure build test demo bench validate format clean

all: build

# Installs the missing Debian packages (apt-get, as root); does nothing when all are there.
deps:
	@bash tools/install-deps.sh

configure:
	@cmake -S . -B $(BUILD_DIR) -G Ninja $(CMAKE_FLAGS) > /dev/null

# Only builds (the packages must be there: `make deps`, `make test` or `make demo` install them).
build: configure
	@cmake --build $(BUILD_DIR)

# Set-up, then every test (C++ unit and end-to-end tests, the find_package consumer).
test:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j 2

# Set-up, then the main job on the bundled default design.
demo:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory build
	@$(MSA) stiffness $(DEMO_DESIGN) --orientation 0,0,0
	@mkdir -p out
	@$(MSA) map $(DEMO_DESIGN) --grid wrist --index min-rot-stiffness,min-trans-stiffness,worst-force-deflection --out out/wrist-map
	@$(MSA) map $(DEMO_DESIGN) --grid pronation-supination --index min-rot-stiffness,worst-moment-deflection --out out/pronation-supination
	@$(MSA) draw $(DEMO_DESIGN) --orientation 0,20,10 --out out/wrist-rehab.png
	@PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 examples/compare_designs.py out/design-comparison.png
	@echo; echo "wrote:"; ls -1 out/*.png out/*.csv out/*.json

# Benchmarks (Google Benchmark), in a separate optimised build for this machine's processor.
bench:
	@$(MAKE) --no-print-directory deps
	@cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DMSA_BUILD_TESTS=OFF \
	  -DMSA_BUILD_BENCHMARKS=ON \
	  -DCMAKE_CXX_FLAGS="-march=native -Wno-maybe-uninitialized" > /dev/null
	@cmake --build build-bench --target msa_bench
	@build-bench/bin/msa_bench --benchmark_min_time=0.2

# The validation report: MSA vs VJM vs the frame model vs CalculiX, into docs/validation.md.
validate:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory build
	@$(BUILD_DIR)/bin/msa_validate > docs/validation.md.tmp && mv docs/validation.md.tmp docs/validation.md
	@cat docs/validation.md

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD_DIR) build-bench
