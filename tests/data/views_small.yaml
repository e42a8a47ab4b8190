# Three views of one hovering aircraft with the briefing overlay: the
# render command writes each to its own folder (and video).
image: {width: 96, height: 54}
frames: {count: 4, fps: 10}
views:
  - {name: cockpit, attach: cockpit, pitch_deg: -10}
  - {name: chase, attach: chase, distance: 30 m, height: 8 m}
  - {name: observer, attach: observer, position: [25, 10, 2]}
terrain:
  mesh: quad.obj
aircraft:
  preset: UH-60M
  position: [0, 0, 6]
overlay: {scale: 1.5}
