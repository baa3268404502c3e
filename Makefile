# Thin wrapper: Debian packages, configure, build, test, demo. See README.md.
BUILD_DIR ?= build
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
DEMO_DESIGN ?= examples/wrist-rehab.yaml
MSA := $(BUILD_DIR)/bin/msa-stiffness

.PHONY: all deps configure build test demo bench validate format clean sanitize fuzz check

# Seconds each fuzzer runs in `make fuzz` (CI: the default).
FUZZ_SECONDS ?= 40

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

# The test suite under AddressSanitizer + UBSan (every test, the program included), then the
# threaded tests under ThreadSanitizer. Any report fails (docs/reliability.md).
sanitize:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory build
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSA_BUILD_PYTHON=OFF \
	  -DMSA_PYTHON_DIR=$(CURDIR)/$(BUILD_DIR)/python \
	  -DMSA_SANITIZE=address,undefined -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" > /dev/null
	@cmake --build build-asan --target msa_tests msa_validate
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  MSA_PROPERTY_RUNS=200 \
	  ctest --test-dir build-asan --output-on-failure -j 2 -E "consumer_find_package"
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSA_BUILD_PYTHON=OFF \
	  -DMSA_PYTHON_DIR=$(CURDIR)/$(BUILD_DIR)/python \
	  -DMSA_SANITIZE=thread -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" > /dev/null
	@cmake --build build-tsan --target msa_threaded_tests
	@TSAN_OPTIONS=halt_on_error=1 build-tsan/bin/msa_threaded_tests

# The libFuzzer harnesses (clang from Debian), each for FUZZ_SECONDS on a copy of its seed
# corpus in fuzz/corpus; a crash, a sanitizer report or an undocumented outcome fails.
fuzz:
	@bash tools/install-deps.sh clang libclang-rt-14-dev
	@$(MAKE) --no-print-directory deps
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMSA_BUILD_TESTS=OFF -DMSA_BUILD_PYTHON=OFF -DMSA_BUILD_FUZZERS=ON > /dev/null
	@cmake --build build-fuzz --target fuzz_design fuzz_poses fuzz_command_line
	@for name in design poses command_line; do \
	  rm -rf build-fuzz/corpus-$$name && mkdir -p build-fuzz/corpus-$$name build-fuzz/findings && \
	  cp fuzz/corpus/$$name/* build-fuzz/corpus-$$name/ && \
	  echo "fuzz_$$name: $(FUZZ_SECONDS) s" && \
	  (cd build-fuzz && bin/fuzz_$$name -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	    -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
	    -artifact_prefix=findings/ corpus-$$name > fuzz-$$name.log 2>&1; \
	    status=$$?; grep -E "^(Done|stat::|SUMMARY|==[0-9]+==)" fuzz-$$name.log; \
	    if [ $$status -ne 0 ]; then tail -60 fuzz-$$name.log; exit 1; fi) || exit 1; \
	done

# Everything CI runs: the README's test command, then the sanitizers and the fuzzers.
check:
	@$(MAKE) --no-print-directory test
	@$(MAKE) --no-print-directory sanitize
	@$(MAKE) --no-print-directory fuzz

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD_DIR) build-bench build-asan build-tsan build-fuzz
