# A 10 m corridor, 2 m wide: marbles of radius 0.5 fit only within 0.5 m of its axis, so
# a robot driving down the middle meets them. For the simulator's integration tests.
image: corridor.png
resolution: 0.1
origin: [-0.5, -1.1, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
wall_height: 2.0
robot: { start: [0.0, 0.0, 0.0] }
marbles:
  count: 3
  radius: 0.5
  colour: [0, 0, 204]
