scene: ../data/sweep_base.yaml
axes:
  - key: aircraft.weight
    values: ["16000 lb", "22000 lb"]
  - key: aircraft.wieght
    values: ["16000 lb"]
