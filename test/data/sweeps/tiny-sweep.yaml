# A small sweep for the tests: 4 designs of the tiny scenario, seconds each.
name: tiny-sweep
base: ../../../scenarios/tiny.yaml
set:
  abstraction.particles: 500
axes:
  localization_module.on_power_w: [4, 8]
  localization_module.boot_time_s: {from: 2, to: 5, step: 3}
requirements: [P_targ >= 0.9, P_coll <= 0.05]
run: {runs: 300, figures: false}
