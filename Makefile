# The two commands of the README:  make run  (set up, build, plan the paper scenario)
#                                  make test (set up, build, run the whole test suite)
BUILD ?= build
JOBS ?= $(shell nproc)
CONFIG ?= configs/paper.yaml
OUT ?= results/paper

.PHONY: all deps configure build run test clean

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSEXTIC_WARNINGS_AS_ERRORS=ON

build: configure
	cmake --build $(BUILD) -j$(JOBS)

run: build
	$(BUILD)/bin/sextic plan $(CONFIG) --out $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD)
