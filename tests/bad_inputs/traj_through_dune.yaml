# Keyframes above the ground, but the straight line between them runs
# through a dune of the default terrain.
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
aircraft:
  preset: UH-60M
trajectory:
  keyframes:
    - {t: 0, position: [-600, 300, 8]}
    - {t: 30, position: [600, 300, 8]}
ground_cover:
  preset: fine_dust
