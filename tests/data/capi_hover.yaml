# The C API tests' scene: a UH-60M hovering 6 m over fine dust on flat
# ground, no terrain mesh, so a model reads in a few milliseconds.
image: {width: 64, height: 36}
camera: {position: [0, -40, 4], look_at: [0, 0, 5], vertical_fov_deg: 50}
aircraft: {preset: UH-60M, weight: "22000 lb", position: [0, 0, 6]}
ground_cover: {preset: fine_dust}
