# Two axes, run as their product (4 cases, weight varying fastest).
scene: sweep_base.yaml
axes:
  - key: ground_cover.preset
    values: [fine_dust, desert_sand]
  - key: aircraft.weight
    range: {from: 16000, to: 22000, count: 2, unit: lb}
