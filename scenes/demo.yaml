# The default demo: a UH-60M at 22,000 lb on a steep approach to the landing
# pad of the default terrain over fine dust, seen from the cockpit (right
# seat, 100 deg wide). The rotor's outwash lifts a cloud that closes over
# the pad in the last seconds: brownout.
image:
  width: 640        # brownout frames (the eye inside hundreds of clusters)
  height: 360       # cost about a second each at this size on 2 cores
frames:
  count: 450        # 15 s
  fps: 30
camera:
  attach: cockpit
  pitch_deg: -12    # looking down over the nose at the pad
  vertical_fov_deg: 65   # 100 deg across at 16:9
sun:
  azimuth_deg: 140
  elevation_deg: 35
terrain:
  mesh: ../assets/terrain/landing_zone.ply
aircraft:
  preset: UH-60M
  weight: "22000 lb"
trajectory:
  keyframes:
    - {t: 0, position: [0, -120, 32]}
    - {t: 8, position: [0, -35, 11]}
    - {t: 13, position: [0, -8, 3]}
    - {t: 15, position: [0, -8, 1.5]}
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 20000
  landing_point: [0, 0, 0]
