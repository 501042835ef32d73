base: scenario.yaml
axes:
  power.base_w: [40]
requirments: [P_targ >= 0.9]
