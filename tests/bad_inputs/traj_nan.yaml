aircraft:
  preset: UH-60M
trajectory:
  csv: traj_nan.csv
ground_cover:
  preset: fine_dust
