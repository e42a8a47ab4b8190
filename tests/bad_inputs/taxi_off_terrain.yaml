# The terrain is 2 km across: a hover taxi to 5 km leaves it.
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
aircraft:
  preset: UH-60M
  position: [0, 0, 40]
trajectory:
  manoeuvres:
    - {manoeuvre: hover_taxi, to: [5000, 0, 0], speed: 30 kt}
ground_cover:
  preset: fine_dust
