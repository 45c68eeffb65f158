# bigworld: the project's main world, 85 m x 56 m, 14 rooms (room 1 is the corridor).
# Images drawn from src/bigworld.layout.yaml by tools/draw-worlds; see docs/worlds.md.
image: bigworld.png
resolution: 0.1
origin: [-42.5, -28.0, 0.0]    # the image centre is the world origin
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
rooms: bigworld_rooms.png
wall_height: 2.0
robot: { start: [0.0, 0.0, 0.0] }   # in the corridor, heading east
marbles:
  count: 20
  radius: 0.5
  colour: [0, 0, 204]
  # Relative chance that a marble spawns in each room (per room, not per m²): the
  # marbles the seed report found per room over 50 runs of 20 (its appendix A.1, table 2).
  spawn_weights: { 1: 5, 2: 65, 3: 75, 4: 52, 5: 72, 6: 158, 7: 17, 8: 118, 9: 100,
                   10: 22, 11: 75, 12: 160, 13: 47, 14: 34 }
