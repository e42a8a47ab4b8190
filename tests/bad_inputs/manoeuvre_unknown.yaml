aircraft:
  preset: UH-60M
  position: [0, 0, 10]
trajectory:
  manoeuvres:
    - {manoeuvre: hover, duration: 2}
    - {manoeuvre: autorotation}
ground_cover:
  preset: fine_dust
