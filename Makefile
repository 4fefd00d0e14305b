# The two commands of the README:  make run  (set up, build the tool, plan the paper scenario)
#                                  make test (set up, build everything, run the whole test suite)
BUILD ?= build
JOBS ?= $(shell nproc)
CONFIG ?= configs/paper.yaml
OUT ?= results/paper

# ccache, when installed (scripts/install-deps.sh installs it), serves a compile whose command and
# inputs it has seen: the core-only check compiles nearly nothing the main build has not. The cache
# lives in the checkout, so a clean clone starts empty (and its timings are honest).
CCACHE := $(shell command -v ccache 2>/dev/null)
export CCACHE_DIR ?= $(CURDIR)/.ccache
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_SLOPPINESS := pch_defines,time_macros,include_file_mtime,include_file_ctime
export CCACHE_MAXSIZE ?= 10G
LAUNCHER := $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))

.PHONY: all deps configure build run test check check-core sanitize-build test-sanitize fuzz-smoke clean

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSEXTIC_WARNINGS_AS_ERRORS=ON $(LAUNCHER)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# Only what the plan needs: the tool and the libraries it links (the tests build with make test).
run: configure
	cmake --build $(BUILD) -j$(JOBS) --target sextic_cli
	$(BUILD)/bin/sextic plan $(CONFIG) --out $(OUT) --force

# The whole suite: the tests, the core alone (every optional back end OFF), the Catch suite under
# AddressSanitizer + UndefinedBehaviorSanitizer, and a short run of each fuzz target over its corpus.
test: check check-core test-sanitize fuzz-smoke

check: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# The core library with NLopt, Ipopt, FCL, pagmo and URDF left out: it configures, builds and passes
# the tests that do not need them (the test objects ask at run time which back ends the build has),
# and the installed package works without them. Its sources compile exactly as in the main build,
# so after `make check` they come from the compiler cache.
check-core: deps
	cmake -S . -B build-core -DCMAKE_BUILD_TYPE=Release -DSEXTIC_WARNINGS_AS_ERRORS=ON $(LAUNCHER) \
	  -DSEXTIC_WITH_NLOPT=OFF -DSEXTIC_WITH_IPOPT=OFF -DSEXTIC_WITH_FCL=OFF -DSEXTIC_WITH_URDF=OFF -DSEXTIC_WITH_PAGMO=OFF -DSEXTIC_WITH_OMPL=OFF \
	  -DSEXTIC_BUILD_BENCHMARKS=OFF -DSEXTIC_BROWSER_TESTS=OFF -DSEXTIC_WITH_PYTHON=OFF
	cmake --build build-core -j$(JOBS)
	cd build-core && ctest --output-on-failure -j$(JOBS)

# The Catch suite under AddressSanitizer + UndefinedBehaviorSanitizer (GCC): every test that
# exercises the library and the tool (not the browser, cluster, Python and packaging tests, which
# the main build runs and which run no code of ours that the Catch suite does not). Sextic's
# libraries and tool are instrumented (at -O1 with line tables, CMakeLists.txt); the test code is
# compiled as in the main build, so its objects come from the compiler cache, and only the targets
# the suite runs are built.
SANITIZE_TARGETS = sextic_tests sextic_alloc_tests sextic_kdl_tests sextic_cli
sanitize-build: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DSEXTIC_WARNINGS_AS_ERRORS=ON $(LAUNCHER) \
	  -DSEXTIC_SANITIZE=ON -DSEXTIC_BUILD_BENCHMARKS=OFF -DSEXTIC_BROWSER_TESTS=OFF
	cmake --build build-asan -j$(JOBS) --target $(SANITIZE_TARGETS)

test-sanitize: sanitize-build
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS) -L catch

# libFuzzer needs clang: the libraries and the four fuzz targets alone, instrumented for coverage,
# ASan and UBSan.
FUZZ_SECONDS ?= 20
fuzz-smoke: deps
	cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ $(LAUNCHER) -DSEXTIC_FUZZ=ON \
	  -DSEXTIC_BUILD_TESTS=OFF -DSEXTIC_BUILD_BENCHMARKS=OFF -DSEXTIC_WITH_PAGMO=OFF -DSEXTIC_WITH_OMPL=OFF -DSEXTIC_WITH_PYTHON=OFF
	cmake --build build-fuzz -j$(JOBS) --target fuzz_config fuzz_evaluate fuzz_scene fuzz_urdf
	scripts/fuzz_smoke.sh build-fuzz $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) build-core build-asan build-fuzz .ccache
