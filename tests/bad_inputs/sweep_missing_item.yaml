scene: ../data/sweep_base.yaml
axes:
  - key: trajectory.keyframes[2].position
    values: [[0, 0, 4]]
