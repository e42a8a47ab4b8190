# 64 approaches of the demo (scenes/demo.yaml: a UH-60M to the pad over the
# default terrain), 20 s of flight each, as six axes of two values: which
# approach keeps the pilot out of brownout longest, and how much do weight,
# ground cover and a breeze matter?
#   build/brownout sweep scenes/sweep_approach.yaml --out out/approach.csv --plot out/approach.png
scene: demo.yaml
axes:
  - key: aircraft.weight
    values: ["16000 lb", "22000 lb"]
  - key: trajectory.manoeuvres[0].initial_speed
    values: ["20 kt", "30 kt"]
  - key: trajectory.manoeuvres[0].glide_slope_deg
    values: [6, 10]
  - key: trajectory.manoeuvres[0].hover_time
    values: [0.5, 3]
  - key: ground_cover.preset
    values: [fine_dust, desert_sand]
  - key: wind.speed
    values: [0, "10 kt"]
  - key: frames.count        # 20 s at the demo's 30 fps, every case
    values: [600]
