# Thin wrapper over CMake presets: the README's two commands are `make demo`
# and `make test`. Everything else is for developers.
PRESET ?= release
JOBS   ?= $(shell nproc)
BUILD  := build/$(PRESET)
# WERROR=ON|OFF sets THIRDEYE_WERROR; unset, the build folder keeps what it has
# (so `make docs` after `make test WERROR=ON` does not rebuild everything).
WERROR ?=
PREFIX ?= $(CURDIR)/install
THIRDEYE := $(BUILD)/apps/thirdeye/thirdeye

.PHONY: all deps configure build test demo install asan fuzz format format-check docs api-docs clean web web-serve web-test web-bench

all: build

deps:
	@scripts/install-deps

configure: deps
	@cmake --preset $(PRESET) $(if $(WERROR),-DTHIRDEYE_WERROR=$(WERROR)) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

demo: build
	@scripts/demo $(THIRDEYE)

install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

asan:
	@$(MAKE) --no-print-directory test PRESET=asan

fuzz: deps
	@cmake --preset fuzz >/dev/null && cmake --build build/fuzz -j $(JOBS) --target fuzzers
	@scripts/run-fuzzers build/fuzz $(or $(FUZZ_SECONDS),60)

docs: build api-docs
	@$(THIRDEYE) config --markdown > docs/configuration.md && echo "wrote docs/configuration.md"

# The API reference (Doxygen, docs/Doxyfile): build/docs/api/html/index.html.
# Fails on any undocumented public name of the modules docs/Doxyfile lists.
api-docs:
	@mkdir -p build/docs/api && doxygen docs/Doxyfile && echo "wrote build/docs/api/html/index.html"

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

# The browser build: a static site in out/web/ (scripts/web-build), and a
# local server with the headers threads need (scripts/web-serve).
web:
	@JOBS=$(JOBS) scripts/web-build

web-serve:
	@scripts/web-serve $(if $(PORT),--port $(PORT))

# The browser build's tests: the portable unit tests compiled to WASM and run
# under node (every variant), then the headless-Chromium end-to-end tests of
# out/web (label `web`, in the native build: its thirdeye makes the fixtures).
web-test: web
	@for v in $$(scripts/web-deps --list); do \
	  cmake --build build/web-$$v -j $(JOBS) && ctest --preset web-$$v -j $(JOBS) || exit 1; done
	@cmake --preset $(PRESET) -DTHIRDEYE_WEB_TESTS=ON $(if $(WERROR),-DTHIRDEYE_WERROR=$(WERROR)) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	@ctest --preset $(PRESET) -L web

# Tracking per frame, WASM (simd-mt and plain in headless Chromium) against
# the native build on the same frames, and the site size (docs/web.md). Needs
# `make build` and `make web` first; WEB_SITE and WEB_BENCH_ARGS (e.g.
# "--rounds 5 --sizes 1280x720") override the defaults.
WEB_SITE ?= out/web
web-bench:
	@tests/web/install
	@node bench/web/tracking-ratio.mjs --site $(WEB_SITE) --native $(THIRDEYE) \
	  --json $(BUILD)/web-bench.json $(WEB_BENCH_ARGS)

clean:
	@rm -rf build
