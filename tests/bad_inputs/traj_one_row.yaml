aircraft:
  preset: UH-60M
  position: [0, 0, 20]
trajectory:
  csv: traj_one_row.csv
ground_cover:
  preset: fine_dust
