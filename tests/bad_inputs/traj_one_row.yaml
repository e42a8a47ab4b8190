aircraft:
  preset: UH-60M
trajectory:
  csv: traj_one_row.csv
ground_cover:
  preset: fine_dust
