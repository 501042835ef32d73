base: no-such-scenario.yaml
axes:
  power.base_w: [40]
