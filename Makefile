# The two commands: `make demo` and `make test`. Everything else is optional.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DVELUM_WERROR=ON
DEMO_CASE ?= cases/filament-2d.toml
# The whole case (t = 30, about 8 s on one core), so that summary.json analyses the limit cycle
# over the case's summary window t = 15-30. A shorter run needs its window moved too, e.g.
# DEMO_SET='--set run.end_time=12 --set summary.t_start=8'.
DEMO_SET ?=
DEMO_OUT ?= out/demo

.PHONY: deps configure build demo test asan format clean

deps:
	@tools/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@OMP_NUM_THREADS=1 $(BUILD)/velum run $(DEMO_CASE) -o $(DEMO_OUT) --overwrite $(DEMO_SET)
	@/usr/bin/python3 scripts/plot_trailing_edge.py $(DEMO_OUT) || true
	@echo "demo output: $(abspath $(DEMO_OUT)) (open its .pvd files in ParaView; trailing_edge.png)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset debug-asan).
asan:
	@JOBS=$(JOBS) scripts/sanitize.sh

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD) build-asan build-fuzz out
