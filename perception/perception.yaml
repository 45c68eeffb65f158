# marblebot-perception parameters (every key optional; these are the defaults).
line_algorithm: split_and_merge   # or incremental (the seed's)
lidar_noise_sigma: auto           # range noise σ for the fit tolerances: auto = estimated
                                  # from each sweep (perception/scan_noise.h), or a fixed σ in m
expected_beams: 200               # a SCAN with another count is dropped
expected_width: 320               # a CAMERA frame of another size is dropped
expected_height: 240
lines:
  theta_max: 0.0025               # rad, the seed's bound (report §3.2.1)
  theta_sigmas: 3.0               # widen θmax by this many standard errors of α
  distance_base: 0.02             # m, + 3 σ: distance tolerance of a point to its line
  min_points: 5
  min_length: 0.25                # m
  merge_alpha: 0.035              # rad, split-and-merge: neighbours closer may merge
  max_alpha_sigma: 0.03           # rad, a line's direction must be known this well
marbles:
  sphere_radius: 0.5              # m
  lidar_min_points: 5             # four noisy points cannot tell a far corner from an arc
  camera_min_inliers: 8
fusion:
  gate: 0.8                       # m, association distance
  confirm_hits: 2                 # sightings before a marble is published in MARBLES
  drop_misses: 4                  # lidar look-throughs that remove a marble
  camera_confirms: true           # a marble is a candidate (source LIDAR or CAMERA) until both sensors saw it
  camera_refute: 2                # frames that should have seen a candidate and did not: refuted
  candidate_confidence: 0.3       # a candidate's confidence, relative to a confirmed marble's
map:
  resolution: 0.1                 # m per cell
  width: 1000                     # cells (or --world sizes the map to a world)
  height: 700
  origin: [-50.0, -35.0]          # m, corner of cell (0, 0)
