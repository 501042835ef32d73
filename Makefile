# Top-level pipeline. `make demo` is the README's first command; `make paper` reproduces every
# case study of the paper from scenarios/ into out/ plus the hardware design comparison.
# Safe with `make -j`: every output directory has exactly one rule writing it.
# The comparison asks the paper's question (duration bounds of 130 s, 120 s and exactly 90 s);
# without --durations, `compare` derives its bounds from the two fronts.

BUILD ?= build
TRADEOFF := $(BUILD)/tradeoff
OUT ?= out
# Extra options for every `tradeoff run` of `make paper`, e.g. RUN_OPTIONS="--runs 2000".
RUN_OPTIONS ?=

PAPER_SCENARIOS := unicycle-open unicycle-narrow unicycle-winding $(if $(wildcard scenarios/rover-room.yaml),rover-room,rover) \
  hardware-ipc hardware-ipc2
# Only the scenarios that exist in scenarios/.
PAPER_PRESENT := $(foreach s,$(PAPER_SCENARIOS),$(if $(wildcard scenarios/$(s).yaml),$(s)))
PAPER_REPORTS := $(foreach s,$(PAPER_PRESENT),$(OUT)/$(s)/report.md)
COMPARE := $(if $(and $(filter hardware-ipc,$(PAPER_PRESENT)),$(filter hardware-ipc2,$(PAPER_PRESENT))),$(OUT)/compare/compare.md)

.PHONY: demo test paper build sweep FORCE

# Installs missing Debian packages (scripts/setup.sh) and configures the build once.
$(BUILD)/build.ninja:
	scripts/setup.sh --no-build
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

# Ninja decides whether anything changed; the executable's time stamp moves only when relinked.
$(TRADEOFF): $(BUILD)/build.ninja FORCE
	cmake --build $(BUILD) --target tradeoff

build: $(TRADEOFF)

demo: $(TRADEOFF)
	$(TRADEOFF) run scenarios/tiny.yaml -o $(OUT)/tiny --force

# After the executable, so that `make -j demo test` never runs two builds in one tree at once.
test: $(TRADEOFF)
	cmake --build $(BUILD)
	cd $(BUILD) && ctest --output-on-failure

paper: $(PAPER_REPORTS) $(COMPARE)
	@echo "paper: $(words $(PAPER_REPORTS)) of $(words $(PAPER_SCENARIOS)) scenarios in $(OUT)/ ($(strip $(PAPER_PRESENT)))"

$(OUT)/%/report.md: scenarios/%.yaml $(TRADEOFF)
	$(TRADEOFF) run $< -o $(OUT)/$* --force -q $(RUN_OPTIONS)

# Predicted versus simulated at every Pareto vertex (scripts/fidelity.sh): out/<name>/fidelity/.
FIDELITY_RUNS ?= 10000
FIDELITY := $(foreach s,$(PAPER_PRESENT),$(OUT)/$(s)/fidelity/summary.txt)
.PHONY: fidelity
fidelity: $(FIDELITY)
	@cat $(FIDELITY)

$(OUT)/%/fidelity/summary.txt: $(OUT)/%/report.md
	scripts/fidelity.sh $(OUT)/$* $(FIDELITY_RUNS) $(TRADEOFF)

$(OUT)/compare/compare.md: $(OUT)/hardware-ipc/report.md $(OUT)/hardware-ipc2/report.md
	$(TRADEOFF) compare $(OUT)/hardware-ipc $(OUT)/hardware-ipc2 -o $(OUT)/compare --durations '<=130,<=120,=90'

# A design sweep (docs/sweep-format.md) into $(OUT)/sweep-<name>/; rerunning resumes it (finished
# designs are kept), SWEEP_OPTIONS="--force" runs everything again, "--engine slurm" uses Slurm.
SWEEP ?= sweeps/hardware-design.yaml
SWEEP_OPTIONS ?=
sweep: $(TRADEOFF)
	$(TRADEOFF) sweep $(SWEEP) -o $(OUT)/sweep-$(basename $(notdir $(SWEEP))) $(SWEEP_OPTIONS)

FORCE:

# prism-models/<scenario>/: the exported PRISM / PRISM-games models, properties and explicit files
# of every shipped scenario at its default settings (see prism-models/README.md). Deterministic:
# `make models-check` regenerates them and fails if they differ from the committed files.
# The 300-waypoint warehouse-patrol is left out: 21 MB of files, and a model.prism that PRISM's
# symbolic engines (the GUI's default) take longer to build than anyone waits (docs/exporters.md).
MODEL_SCENARIOS := $(filter-out warehouse-patrol,$(basename $(notdir $(wildcard scenarios/*.yaml))))
.PHONY: models models-check
models: $(TRADEOFF)
	@for s in $(MODEL_SCENARIOS); do \
	  echo "models: $$s"; rm -rf prism-models/$$s; \
	  $(TRADEOFF) export scenarios/$$s.yaml -o prism-models/$$s -q > /dev/null || exit 1; \
	  rm -f prism-models/$$s/scenario.hash; \
	done
models-check: models
	git diff --exit-code -- prism-models && test -z "$$(git status --porcelain -- prism-models)"

# libFuzzer targets of fuzz/ (clang): each runs FUZZ_SECONDS seconds from the seeds in
# fuzz/corpus/<target>/; new inputs go to $(FUZZ_BUILD)/fuzz-corpus/, crashes to fuzz-artifacts/.
FUZZ_SECONDS ?= 60
FUZZ_BUILD ?= build-fuzz
FUZZ_TARGETS := scenario_loader mdp_json explicit_reader prism_log prism_strategy
.PHONY: fuzz
fuzz:
	CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DTRADEOFF_FUZZ=ON -DTRADEOFF_BENCH=OFF > /dev/null
	cmake --build $(FUZZ_BUILD) --target fuzz_all
	@for t in $(FUZZ_TARGETS); do \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  mkdir -p $(FUZZ_BUILD)/fuzz-corpus/$$t $(FUZZ_BUILD)/fuzz-artifacts; \
	  $(FUZZ_BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/fuzz-artifacts/$$t- \
	    $(FUZZ_BUILD)/fuzz-corpus/$$t fuzz/corpus/$$t || exit 1; \
	done
