# Thin wrapper over CMake. The first two targets are the README's two commands.
#   make demo   install what is missing, build, run the main job on the nominal gear
#   make test   install what is missing (with Chromium for the report test), build,
#               run the whole test suite (CTest), then the same suite (less the
#               Chromium rendering) under AddressSanitizer + UBSan, then each fuzzer
#               for FUZZ_SMOKE_SECONDS (so they stay built and working)
#   make fuzz   the libFuzzer targets (tests/fuzz/), each for FUZZ_SECONDS
#   make install PREFIX=P   build, then install the library, headers, pkg-config
#               file, CMake package, the tool and its manual page under P
#               (default /usr/local)
#   make dist   a source archive shimmy-VERSION.tar.gz of the committed tree (git archive)
BUILD      ?= build
BUILD_SAN  ?= build-san
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_SMOKE_SECONDS ?= 5
FUZZ_TARGETS = ini parse cli
FUZZ_SAN = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
PREFIX     ?= /usr/local

.PHONY: all deps build demo test test-fast sanitize install dist fuzz-build fuzz fuzz-smoke bench clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)/shimmy out

test-fast: build
	@bash scripts/install-deps.sh --report
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

sanitize: deps
	@cmake -S . -B $(BUILD_SAN) -DCMAKE_BUILD_TYPE=Debug -DSHIMMY_SANITIZE=ON $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD_SAN) -j $(JOBS)
	@cd $(BUILD_SAN) && ctest --output-on-failure -j $(JOBS) -LE 'slow|snapshot'

# clang with libFuzzer; only the fuzz targets are built there.
fuzz-build: deps
	@cmake -S . -B $(BUILD_FUZZ) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHIMMY_FUZZ=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_C_FLAGS="$(FUZZ_SAN)" -DCMAKE_CXX_FLAGS="$(FUZZ_SAN)" >/dev/null
	@cmake --build $(BUILD_FUZZ) -j $(JOBS) $(foreach t,$(FUZZ_TARGETS),--target fuzz_$(t))

# Each target from its seed corpus (copied: the runs' finds stay in the
# build folder), with its dictionary; a crash, leak or timeout fails.
FUZZ_RUN = for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(BUILD_FUZZ)/corpus/$$t && cp -n tests/fuzz/corpus/$$t/* $(BUILD_FUZZ)/corpus/$$t/ && \
	  (cd $(BUILD_FUZZ) && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp ./tests/fuzz/fuzz_$$t \
	    -max_total_time=$$secs -timeout=30 -rss_limit_mb=4096 -close_fd_mask=3 \
	    -print_final_stats=1 -dict=$(CURDIR)/tests/fuzz/$$t.dict corpus/$$t \
	    >fuzz_$$t.log 2>&1) || { tail -40 $(BUILD_FUZZ)/fuzz_$$t.log; exit 1; }; \
	  echo "fuzz_$$t: $$(grep -h 'stat::number_of_executed_units' $(BUILD_FUZZ)/fuzz_$$t.log | awk '{print $$2}') runs in $$secs s, no crash, no leak"; \
	done

fuzz: fuzz-build
	@secs=$(FUZZ_SECONDS); $(FUZZ_RUN)

fuzz-smoke: fuzz-build
	@secs=$(FUZZ_SMOKE_SECONDS); $(FUZZ_RUN)

test: test-fast sanitize fuzz-smoke

install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

VERSION = $(shell grep -m1 -o 'shimmy VERSION [0-9.]*' CMakeLists.txt | cut -d' ' -f3)
dist:
	@git archive --prefix=shimmy-$(VERSION)/ -o shimmy-$(VERSION).tar.gz HEAD
	@echo "shimmy-$(VERSION).tar.gz"

bench: build
	@bash scripts/install-deps.sh --bench
	@bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(BUILD_SAN) out
