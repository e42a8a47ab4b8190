image: {width: 64, height: 36}
camera: {attach: chase}
compare:
  - {preset: UH-60M}
  - {preset: CH-47F}
  - {preset: Bell-407}
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 12]}
    - {t: 3, position: [0, 0, 6]}
ground_cover:
  preset: fine_dust
