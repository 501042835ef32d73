base: scenario.yaml
axes:
  power.base_w: [40, 44]
  localization_module.on_powr_w: [4, 8]
