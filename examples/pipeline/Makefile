# An example pipeline over two scenarios, as a PRISM user's Makefile would run it: abstract, the
# front, a schedule chosen by its requirements and sigma_off for comparison, their closed-loop
# validation, and (where a PRISM is installed) the chosen schedule checked in PRISM. Run it with
# `make -j2` from this folder (or `make -C examples/pipeline -j2` from the top); a second `make`
# does nothing, and an edited scenario reruns its own chain only.
#
# Settable on the command line: TRADEOFF, SCENARIO_DIR, NAMES, OUT, PARTICLES, RUNS,
# REQUIREMENTS, PRISM (default: $TRADEOFF_PRISM, else `prism` on PATH, else no PRISM check).

TOP := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
TRADEOFF ?= $(TOP)/build/tradeoff
SCENARIO_DIR ?= $(TOP)/scenarios
NAMES ?= tiny rover
OUT ?= out
PARTICLES ?= 500
RUNS ?= 500
REQUIREMENTS ?= P_targ>=0.9,P_coll<=0.1
PRISM ?= $(or $(TRADEOFF_PRISM),$(shell command -v prism 2>/dev/null))

# make -j runs several commands on one output directory (the front and sigma_off both read the
# new MDP): each waits for the other's lock instead of failing with exit 6.
export TRADEOFF_WAIT_LOCK := forever

results := $(foreach n,$(NAMES),$(OUT)/$(n)/validation.json $(if $(PRISM),$(OUT)/$(n)/prism-check.txt))

all: $(results)
.PHONY: all clean
# Every file of the chain is a result of its own (make would otherwise delete the intermediate
# ones, and rebuild them next time).
.SECONDARY:

# 1. The MDP and every exported model (a new MDP also removes what was derived from the old one).
$(OUT)/%/mdp.json: $(SCENARIO_DIR)/%.yaml
	$(TRADEOFF) abstract $< -o $(@D) -N $(PARTICLES) -q

# 2. The exact Pareto front, and sigma_off, beside each other (both lock OUT: one waits).
$(OUT)/%/pareto.csv: $(OUT)/%/mdp.json
	$(TRADEOFF) pareto $(@D) -q

$(OUT)/%/sigma_off.csv: $(OUT)/%/mdp.json
	$(TRADEOFF) schedule $(@D) --sigma off -o $@ -q

# 3. The cheapest schedule that meets the requirements (and the model that fixes it, for PRISM).
$(OUT)/%/schedule.csv: $(OUT)/%/pareto.csv
	$(TRADEOFF) schedule $(@D) --minimize E_energy --subject-to "$(REQUIREMENTS)" -q

# 4. Both schedules in closed loop (OUT/scenario.yaml, copied by abstract, gives the robot).
$(OUT)/%/validation.json: $(OUT)/%/schedule.csv $(OUT)/%/sigma_off.csv
	$(TRADEOFF) simulate $(@D) --schedule $(@D)/schedule.csv --schedule $(@D)/sigma_off.csv -R $(RUNS) -q

# 5. PRISM's P_targ of the chosen schedule, on the DTMC that `schedule` wrote beside it.
$(OUT)/%/prism-check.txt: $(OUT)/%/schedule.csv
	$(PRISM) $(@D)/schedule.prism -pf 'P=? [ F "targ" ]' > $@.log 2>&1 || { cat $@.log; exit 1; }
	grep '^Result:' $@.log > $@

clean:
	rm -rf $(OUT)
