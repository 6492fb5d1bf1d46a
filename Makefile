# hyposcope: a thin wrapper around CMake, in the way Neovim's Makefile wraps its build.
#   make          build Release into build/
#   make deps     install missing Debian 12 packages (idempotent)
#   make test     deps + build + the whole ctest suite
#   make serve    deps + build + the web inspector on the bundled datasets (prints its URL)
#   make bench    deps + build + every benchmark under bench/
#   make clean    remove build/
BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= 2
CMAKE      ?= cmake
CTEST      ?= ctest

.PHONY: all deps configure build test serve bench clean

all: build

deps:
	@./tools/install-deps.sh

configure: $(BUILD_DIR)/CMakeCache.txt

$(BUILD_DIR)/CMakeCache.txt:
	$(CMAKE) -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: configure
	$(CMAKE) --build $(BUILD_DIR) -j$(JOBS)

test: deps
	$(MAKE) --no-print-directory build
	$(CTEST) --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

serve: deps
	$(MAKE) --no-print-directory build
	./tools/serve.sh $(BUILD_DIR)

bench: deps
	$(MAKE) --no-print-directory build
	./tools/bench.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR)
