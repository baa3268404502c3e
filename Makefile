# Thin wrapper: Debian packages, configure, build, test, demo. See README.md.
BUILD_DIR ?= build
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
DEMO_DESIGN ?= examples/wrist-rehab.yaml
MSA := $(BUILD_DIR)/bin/msa-stiffness

.PHONY: all deps configure build test demo format clean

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

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD_DIR)
