scene: ../data/sweep_base.yaml
axes:
  - key: aircraft.weight
    values: []
