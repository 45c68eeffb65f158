# smallworld: 14 m x 10 m, two rooms joined by one doorway.
# Images drawn from src/smallworld.layout.yaml by tools/draw-worlds; see docs/worlds.md.
image: map.png
resolution: 0.1
origin: [0.0, 0.0, 0.0]      # the image centre is the world origin
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
rooms: rooms.png
wall_height: 2.0
robot: { start: [0.3, 0.3, 0.0] }  # in room 1, facing the east room
marbles:
  count: 1
  radius: 0.1
  colour: [0, 0, 204]
  # no spawn_weights: uniform over the free area
