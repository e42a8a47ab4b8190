aircraft:
  preset: UH-60M
trajectory:
  manoeuvres:
    - manoeuvre: approach
      touchdown: [0, 0, 0]
      initial_speed: 40 kt
      initial_height: 150 ft
      deceleration: 0.05
ground_cover:
  preset: fine_dust
