base: scenario.yaml
axes:
  localization_module.boot_time_s: [2, 5]
  power.base_w: [42, -1]
