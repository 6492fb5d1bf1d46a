# hyposcope: a thin wrapper around CMake, in the way Neovim's Makefile wraps its build.
#   make          build Release into build/
#   make deps     install missing Debian 12 packages (idempotent)
#   make test     deps + build + the whole ctest suite
#   make serve    deps + build + the web inspector on the bundled datasets (prints its URL)
#   make bench    deps + build + every benchmark under bench/
#   make test-sanitize  the whole suite built with AddressSanitizer + UndefinedBehaviorSanitizer
#   make test-tsan      ThreadSanitizer over the server, live-trace and concurrent-planning tests
#   make fuzz     clang-14 + libFuzzer; builds build-fuzz/ and runs each fuzz target FUZZ_SECONDS (docs/fuzzing.md)
#   make clean    remove build/
BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= 2
CMAKE      ?= cmake
CTEST      ?= ctest

SANITIZE_DIR ?= build-asan
TSAN_DIR     ?= build-tsan
FUZZ_DIR     ?= build-fuzz
FUZZ_SECONDS ?= 20
# Sanitizer builds at -O1 with line tables only: a test file compiles in half the time of -O2 -g
# (31 s -> 15 s under ASan, docs/fuzzing.md) and reports keep their file:line.
SANITIZE_OPT ?= -O1 -g1 -DNDEBUG
# Sanitizer runs stop at the first report; leaks inside the GL driver are not ours.
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
                LSAN_OPTIONS=suppressions=$(CURDIR)/tools/sanitizers/lsan.supp:print_suppressions=0 \
                TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/tools/sanitizers/tsan.supp
TSAN_TESTS ?= Server|Session|LiveTrace|TraceFollower|Concurrent|Font

.PHONY: all deps configure build test serve bench clean test-sanitize test-tsan fuzz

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

test-sanitize: deps
	$(CMAKE) -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYPOSCOPE_SANITIZE=address,undefined \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_OPT)" -DHYPOSCOPE_BUILD_BENCH=OFF
	$(CMAKE) --build $(SANITIZE_DIR) -j$(JOBS)
	$(SANITIZER_ENV) $(CTEST) --test-dir $(SANITIZE_DIR) --output-on-failure -j$(JOBS)

test-tsan: deps
	$(CMAKE) -S . -B $(TSAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYPOSCOPE_SANITIZE=thread \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_OPT)" -DHYPOSCOPE_BUILD_BENCH=OFF
	$(CMAKE) --build $(TSAN_DIR) -j$(JOBS)
	$(SANITIZER_ENV) $(CTEST) --test-dir $(TSAN_DIR) --output-on-failure -j$(JOBS) -R '$(TSAN_TESTS)'

# Not part of `make test`: the fuzz build needs clang, which only this target installs.
fuzz:
	@./tools/install-deps.sh --fuzz
	./tools/fuzz.sh --build $(FUZZ_DIR) --seconds $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(TSAN_DIR) $(FUZZ_DIR)
