# hardware-design: the paper's hardware question (Sec. VI-C) generalised. Which computer and which
# localization module give the required performance for the least energy? Two computers (the IPC,
# i3: localization processed at 10 Hz and 44 W base power; the IPC2, i5: 16 Hz and 42 W) times the
# module's on-power (4, 8, 12 W) times its boot time (2, 5, 10 s): 18 designs on the route of
# scenarios/hardware-ipc.yaml, at 2,000 particles so that the sweep takes minutes on two cores.
# Run: tradeoff sweep sweeps/hardware-design.yaml -o out/sweep-hardware (docs/sweep-format.md).
name: hardware-design
base: ../scenarios/hardware-ipc.yaml
set:
  abstraction.particles: 2000
axes:
  computer:
    IPC: {sensors.localization.rate_hz: 10, power.base_w: 44.0}
    IPC2: {sensors.localization.rate_hz: 16, power.base_w: 42.0}
  localization_module.on_power_w: [4, 8, 12]
  localization_module.boot_time_s: [2, 5, 10]
requirements: [P_targ >= 0.95, P_coll <= 0.02, E_duration <= 130]
run:
  runs: 2000
  threads: 1
