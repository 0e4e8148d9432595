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

.PHONY: all deps configure build test demo install asan fuzz format format-check docs clean web web-serve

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

docs: build
	@$(THIRDEYE) config --markdown > docs/configuration.md && echo "wrote docs/configuration.md"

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

clean:
	@rm -rf build
