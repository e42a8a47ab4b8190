aircraft:
  preset: UH-60M
  position: [0, 0, 20]
trajectory:
  csv: traj_through_ground.csv
ground_cover:
  preset: fine_dust
