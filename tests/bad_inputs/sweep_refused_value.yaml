scene: ../data/sweep_base.yaml
axes:
  - key: ground_cover.preset
    values: [fine_dust, desert_sand]
  - key: aircraft.weight
    values: ["16000 lb", "-5 lb", "22000 lb"]
