aircraft:
  preset: UH-60M
trajectory:
  csv: traj_unsorted.csv
ground_cover:
  preset: fine_dust
