# The sweep benchmark's smaller run: 8 of scenes/sweep_approach.yaml's
# approaches (weight, approach speed, ground cover), 20 s flights each.
#   time build/brownout sweep bench/sweep_approach_8.yaml --jobs 1 --out /tmp/s1.csv
#   time build/brownout sweep bench/sweep_approach_8.yaml --jobs 2 --out /tmp/s2.csv
#   time mpirun -np 2 build/brownout sweep bench/sweep_approach_8.yaml --out /tmp/s3.csv
scene: ../scenes/demo.yaml
axes:
  - key: aircraft.weight
    values: ["16000 lb", "22000 lb"]
  - key: trajectory.manoeuvres[0].initial_speed
    values: ["20 kt", "30 kt"]
  - key: ground_cover.preset
    values: [fine_dust, desert_sand]
  - key: frames.count
    values: [600]
