scene: ../data/sweep_base.yaml
axes:
  - {key: aircraft.weight, values: [20000]}
cases:
  - {aircraft.weight: 20000}
