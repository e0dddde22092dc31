# Thin wrapper over CMake. The first two targets are the README's two commands.
#   make demo   install what is missing, build, run the main job on the nominal gear
#   make test   install what is missing (with Chromium for the report test), build,
#               run the whole test suite (CTest), then the same suite (less the
#               Chromium rendering) under AddressSanitizer + UBSan
#   make install PREFIX=P   build, then install the library, headers, pkg-config
#               file, CMake package, the tool and its manual page under P
#               (default /usr/local)
BUILD      ?= build
BUILD_SAN  ?= build-san
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
PREFIX     ?= /usr/local

.PHONY: all deps build demo test test-fast sanitize install bench clean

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

test: test-fast sanitize

install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

bench: build
	@bash scripts/install-deps.sh --bench
	@bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(BUILD_SAN) out
