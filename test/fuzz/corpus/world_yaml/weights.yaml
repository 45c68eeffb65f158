image: map.png
resolution: 0.1
origin: [0.0, 0.0, 0.0]
rooms: rooms.png
marbles: { count: 2, radius: 0.1, spawn_weights: { 1: 1.0, 2: 0.5 } }
robot: { start: [0.2, 0.2, 0.0] }
wall_height: 1.5
