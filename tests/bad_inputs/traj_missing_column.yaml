aircraft:
  preset: UH-60M
trajectory:
  csv: traj_missing_column.csv
ground_cover:
  preset: fine_dust
