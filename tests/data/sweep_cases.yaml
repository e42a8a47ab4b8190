# Listed cases: the base scene itself (its own end point, no wind) and two
# others. (In YAML's {...} style a key holding [N] must be quoted.)
scene: sweep_base.yaml
cases:
  - trajectory.keyframes[1].position: [0, 0, 3]
    wind.speed: 0
  - trajectory.keyframes[1].position: [0, 0, 2]
    wind.speed: "10 kt"
  - {"trajectory.keyframes[1].position": [0, 0, 8], wind.speed: 5}
