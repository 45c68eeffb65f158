# fiveroom: the seed's 5-room Q-learning world (appendix A.3): doorways 1-2, 2-3, 3-4,
# 3-5; start in room 3. Images drawn from src/fiveroom.layout.yaml by tools/draw-worlds.
image: fiveroom.png
resolution: 0.1
origin: [-13.0, -10.0, 0.0]    # the image centre is the world origin
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
rooms: fiveroom_rooms.png
wall_height: 2.0
robot: { start: [-1.5, 1.5, 0.0] }  # in room 3, facing room 4
marbles:
  count: 5
  radius: 0.5
  colour: [0, 0, 204]
  # Relative chance per room: the seed's room probabilities for rooms 1..5 (appendix
  # A.1, table 3), the ones its Q-learning test used for this world.
  spawn_weights: { 1: 0.012232, 2: 0.061057, 3: 0.078610, 4: 0.059975, 5: 0.117993 }
