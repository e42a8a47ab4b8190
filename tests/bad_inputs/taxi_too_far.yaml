aircraft:
  preset: UH-60M
  position: [0, 0, 10]
trajectory:
  manoeuvres:
    - {manoeuvre: hover_taxi, to: [1e12, 0, 0], speed: 1 kt}
ground_cover:
  preset: fine_dust
