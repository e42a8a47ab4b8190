aircraft:
  preset: UH-60M
  position: [0, -300, 40]
trajectory:
  manoeuvres:
    - {manoeuvre: approach, touchdown: [0, 0, 0]}
ground_cover:
  preset: fine_dust
