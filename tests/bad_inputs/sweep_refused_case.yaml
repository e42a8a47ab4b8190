scene: ../data/sweep_base.yaml
cases:
  - {aircraft.preset: UH-60M}
  - {aircraft.preset: UH-61}
