# regrip: the two commands of the README, and a few more.
#   make demo       install what is missing, build (Release), run the main job
#   make test       install, build, run every test (CTest)
#   make test-asan  the same tests under AddressSanitizer + UndefinedBehaviorSanitizer
#   make format     clang-format -i every C++ file (the repo's .clang-format)
#   make format-check  the same as a dry run: lists what would change, fails if anything would
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
REGRIP      = $(BUILD)/regrip

.PHONY: deps build demo test test-asan bench format format-check clean

deps:
	@bash scripts/install-deps

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

STORE      ?= $(BUILD)/ring_card.db

# The main job on the bundled puzzle: check it, grow the roadmap (paper Algorithm 1,
# from the operator queries) and compute the grasp zones once, solve `change` for the
# robot end to end (object path, grasp sequence with hand-offs, arm motions), check
# the plan with the independent validator and write a page that plays it.
demo: build
	$(REGRIP) scene check
	@test -f $(STORE) || $(REGRIP) roadmap build --store $(STORE)
	$(REGRIP) zones build --store $(STORE)
	$(REGRIP) roadmap info --store $(STORE)
	$(REGRIP) solve --store $(STORE) --problem change -o $(BUILD)/change_plan.json
	$(REGRIP) plan validate $(BUILD)/change_plan.json
	$(REGRIP) view --plan $(BUILD)/change_plan.json -o $(BUILD)/change.html
	@echo "plan of 'change': $(BUILD)/change_plan.json; open $(BUILD)/change.html in a browser to watch it"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

$(ASAN_BUILD)/CMakeCache.txt:
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREGRIP_SANITIZE=ON -DREGRIP_BUILD_BENCH=OFF

test-asan: deps $(ASAN_BUILD)/CMakeCache.txt
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/regrip_bench_kernels

# Every C++ file of the library, the CLI, the tests and the benchmarks (not the build trees).
CLANG_FORMAT ?= clang-format
FORMAT_DIRS  ?= src include test bench
FORMAT_FILES  = $(shell find $(FORMAT_DIRS) -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)

format:
	@echo "clang-format -i: $(words $(FORMAT_FILES)) files in $(FORMAT_DIRS)"
	@$(CLANG_FORMAT) -i --style=file $(FORMAT_FILES)

format-check:
	@echo "clang-format --dry-run -Werror: $(words $(FORMAT_FILES)) files in $(FORMAT_DIRS)"
	@$(CLANG_FORMAT) --dry-run -Werror --style=file $(FORMAT_FILES)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
