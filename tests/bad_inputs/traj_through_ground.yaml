aircraft:
  preset: UH-60M
trajectory:
  csv: traj_through_ground.csv
ground_cover:
  preset: fine_dust
