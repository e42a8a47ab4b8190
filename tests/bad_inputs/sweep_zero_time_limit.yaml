# A case time limit of zero: no case could finish.
scene: ../data/sweep_base.yaml
axes:
  - {key: wind.speed, values: [0, 5]}
case_time_limit_s: 0
