# Thin wrapper: Debian packages, configure, build, test, demo. See README.md.
BUILD_DIR ?= build
# Unity builds (CMake compiles the sources of a target eight at a time): a fresh build takes about
# 30 % less time (TSan tree: 173 s instead of 243 s for the program). The code is kept valid for
# them: no two files define the same name in an anonymous namespace (docs/architecture.md).
UNITY = -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release $(UNITY)
DEMO_DESIGN ?= examples/wrist-rehab.yaml
MSA := $(BUILD_DIR)/bin/msa-stiffness

.PHONY: all deps configure configure-fuzz build test demo bench validate format clean sanitize fuzz check

# Seconds each fuzzer runs in `make fuzz` (CI: the default).
FUZZ_SECONDS ?= 30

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
# Builds only what it runs (the program and the Python package), not the test suite.
demo:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory configure
	@cmake --build $(BUILD_DIR) --target msa-stiffness _core
	@$(MSA) stiffness $(DEMO_DESIGN) --orientation 0,0,0
	@mkdir -p out
	@$(MSA) map $(DEMO_DESIGN) --grid wrist --point tool --index effective-rot-stiffness,effective-trans-stiffness --cut effective-rot-stiffness:3 --out out/wrist-map
	@$(MSA) map $(DEMO_DESIGN) --grid pronation-supination --index effective-rot-stiffness,min-rot-stiffness --out out/pronation-supination
	@$(MSA) draw $(DEMO_DESIGN) --orientation 0,20,10 --out out/wrist-rehab.png
	@$(MSA) compare examples/wrist-rehab.yaml examples/agile-eye.yaml examples/middle-actuated.yaml --workspace wrist --modes --index effective-rot-stiffness,effective-trans-stiffness --point tool --out out/modes-comparison
	@$(MSA) optimize examples/wrist-study.yaml --evaluations 600 --out out/wrist-study --quiet
	@echo; echo "wrote:"; ls -1 out/*.png out/*.csv out/*.json out/wrist-study/*

# Benchmarks (Google Benchmark), in a separate optimised build for this machine's processor, then
# end to end (the program on CSV and .npy files, Python's batch: MSA_BENCH_POSES, default 1e7).
# -march=native lets GCC 12 inline AVX-512 intrinsics whose own headers warn
# (-Wuninitialized, -Warray-bounds in avx512fintrin.h on AVX-512 machines): warnings, never
# errors, here.
bench:
	@$(MAKE) --no-print-directory deps
	@cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DMSA_BUILD_TESTS=OFF $(UNITY) \
	  -DMSA_BUILD_BENCHMARKS=ON \
	  -DCMAKE_CXX_FLAGS="-march=native -Wno-maybe-uninitialized -Wno-error=uninitialized -Wno-error=maybe-uninitialized -Wno-error=array-bounds" > /dev/null
	@cmake --build build-bench --target msa_bench
	@build-bench/bin/msa_bench --benchmark_min_time=0.2

# The validation report: MSA vs VJM vs the frame model vs CalculiX, into docs/validation.md.
validate:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory build
	@$(BUILD_DIR)/bin/msa_validate --large-deflection-csv $(BUILD_DIR)/large-deflection.csv > docs/validation.md.tmp && mv docs/validation.md.tmp docs/validation.md
	@/usr/bin/python3 tools/plot_large_deflection.py $(BUILD_DIR)/large-deflection.csv docs/images/large-deflection.png
	@cat docs/validation.md

FUZZERS = design poses command_line study mechanism parallel

# One clang build tree instrumented with AddressSanitizer + UBSan and libFuzzer's coverage
# (build-fuzz, -O1 -g1) serves both the sanitized test suite and the fuzzers: one build instead
# of two. The program it builds runs the ordinary build's Python package for pictures.
SANITIZED_BUILD = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSA_BUILD_PYTHON=OFF $(UNITY) \
  -DMSA_PYTHON_DIR=$(CURDIR)/$(BUILD_DIR)/python -DMSA_BUILD_FUZZERS=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"

configure-fuzz:
	@bash tools/install-deps.sh clang libclang-rt-14-dev
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja $(SANITIZED_BUILD) > /dev/null

# The test suite under AddressSanitizer + UBSan (every test, the program included; clang, in
# build-fuzz), then the threaded tests under ThreadSanitizer (GCC), both at -O1 (ASan's advice;
# quicker to build). Any report fails (docs/reliability.md). MSA_SANITIZED trims the heaviest
# numerical sweeps. Pictures use the ordinary build's Python package (only its extension is
# built for that).
sanitize:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory configure
	@cmake --build $(BUILD_DIR) --target _core
	@$(MAKE) --no-print-directory configure-fuzz
	@cmake --build build-fuzz --target msa_tests msa_validate
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  MSA_PROPERTY_RUNS=100 MSA_SANITIZED=1 \
	  ctest --test-dir build-fuzz --output-on-failure -j 2 -E "consumer_find_package"
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSA_BUILD_PYTHON=OFF \
	  $(UNITY) -DMSA_PYTHON_DIR=$(CURDIR)/$(BUILD_DIR)/python \
	  -DMSA_SANITIZE=thread -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" > /dev/null
	@cmake --build build-tsan --target msa_threaded_tests
	@TSAN_OPTIONS=halt_on_error=1 MSA_SANITIZED=1 build-tsan/bin/msa_threaded_tests

# The libFuzzer harnesses (clang from Debian, the build tree of make sanitize), each for
# FUZZ_SECONDS on a copy of its seed corpus in fuzz/corpus, two at a time (one core each); a
# crash, a sanitizer report or an undocumented outcome fails.
fuzz:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory configure-fuzz
	@cmake --build build-fuzz --target $(addprefix fuzz_,$(FUZZERS))
	@$(MAKE) --no-print-directory -j 2 --output-sync=target $(addprefix fuzz-run-,$(FUZZERS))

fuzz-run-%:
	@rm -rf build-fuzz/corpus-$* && mkdir -p build-fuzz/corpus-$* build-fuzz/findings && \
	  cp fuzz/corpus/$*/* build-fuzz/corpus-$*/ && \
	  cd build-fuzz && bin/fuzz_$* -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	    -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
	    -artifact_prefix=findings/ corpus-$* > fuzz-$*.log 2>&1; \
	  status=$$?; echo "fuzz_$*: $(FUZZ_SECONDS) s"; \
	  grep -E "^(Done|stat::|SUMMARY|==[0-9]+==)" fuzz-$*.log; \
	  if [ $$status -ne 0 ]; then tail -60 fuzz-$*.log; exit 1; fi

# Everything CI runs: the README's test command, then the sanitizers and the fuzzers.
check:
	@$(MAKE) --no-print-directory test
	@$(MAKE) --no-print-directory sanitize
	@$(MAKE) --no-print-directory fuzz

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD_DIR) build-bench build-tsan build-fuzz
