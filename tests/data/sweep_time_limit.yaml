# Three listed cases, the middle one a 10-minute flight (18,000 frames)
# under a 15 s wall-time limit per case: it fails with its reason in its
# row, the two 0.3 s flights around it fly, and the sweep exits 1.
scene: sweep_base.yaml
case_time_limit_s: 15
cases:
  - {frames.count: 10}
  - {frames.count: 18000}
  - {frames.count: 10}
