# bigworld: 14 rooms along a corridor. Drawn by tools/draw-worlds; see docs/worlds.md.
# Metres in the layout frame: origin at the image's lower-left corner, x east, y north
# (the world YAML puts the image centre at (0, 0): world = layout - (42.5, 28)).
# A room's rect is [x0, y0, x1, y1]; walls are centred on its edges (on the border the
# whole wall is inside it), so rooms that share an edge share a wall. Where no room is
# drawn, the image is solid (outside the building, or a service shaft).
description: >-
  a corridor (room 1) running east from the west wall to a hall (room 9); offices and
  halls north and south of it, four of them reached only through another room
size: [85.0, 56.0]
resolution: 0.1
wall_thickness: 0.2
rooms:
  - { label: 1, name: corridor, rect: [0.0, 26.0, 68.0, 30.0] }
  - { label: 2, name: archive, rect: [0.0, 44.0, 18.0, 56.0] }
  - { label: 3, name: west office, rect: [0.0, 30.0, 18.0, 44.0] }
  - { label: 4, name: closet, rect: [18.0, 30.0, 22.0, 35.0] }
  - { label: 5, name: pillar hall, rect: [22.0, 30.0, 42.0, 45.0] }
  - { label: 6, name: back room, rect: [22.0, 45.0, 42.0, 56.0] }
  - { label: 7, name: lobby, rect: [42.0, 30.0, 56.0, 40.0] }
  - { label: 8, name: store, rect: [42.0, 40.0, 62.0, 56.0] }
  - { label: 9, name: east hall, rect: [68.0, 18.0, 85.0, 38.0] }
  - { label: 10, name: south-west office, rect: [0.0, 12.0, 16.0, 26.0] }
  - { label: 11, name: inner office, rect: [0.0, 0.0, 16.0, 12.0] }
  - { label: 12, name: workshop, rect: [16.0, 10.0, 36.0, 26.0] }
  - { label: 13, name: small office, rect: [56.0, 30.0, 62.0, 40.0] }
  - { label: 14, name: lab, rect: [36.0, 12.0, 56.0, 26.0] }
doorways:
  # `at` is the doorway's centre along the shared wall: x on an east-west wall,
  # y on a north-south wall.
  - { rooms: [1, 3], at: 9.0, width: 2.0 }
  - { rooms: [3, 2], at: 13.0, width: 2.0 }
  - { rooms: [1, 4], at: 20.0, width: 1.6 }
  - { rooms: [1, 5], at: 32.0, width: 2.4 }
  - { rooms: [5, 6], at: 26.0, width: 2.0 }
  - { rooms: [6, 8], at: 50.0, width: 2.0 }
  - { rooms: [1, 7], at: 45.0, width: 2.0 }
  - { rooms: [7, 8], at: 52.0, width: 2.0 }
  - { rooms: [1, 13], at: 59.0, width: 1.8 }
  - { rooms: [1, 9], at: 28.0, width: 2.4 }
  - { rooms: [1, 10], at: 8.0, width: 2.0 }
  - { rooms: [10, 11], at: 4.0, width: 2.0 }
  - { rooms: [1, 12], at: 28.0, width: 2.4 }
  - { rooms: [1, 14], at: 40.0, width: 2.0 }
  - { rooms: [12, 14], at: 16.0, width: 2.0 }
obstacles:
  - [6.0, 36.0, 8.0, 37.5]      # a desk in room 3
  - [29.0, 37.0, 30.0, 38.0]    # pillars in room 5
  - [34.0, 37.0, 35.0, 38.0]
  - [47.0, 46.0, 49.0, 47.5]    # crates in room 8
  - [55.0, 50.0, 56.5, 52.0]
  - [74.0, 26.0, 75.0, 27.0]    # a pillar and a crate in room 9
  - [78.0, 32.0, 80.0, 34.0]
  - [22.0, 16.0, 24.0, 18.0]    # benches in room 12
  - [29.0, 19.0, 31.0, 20.5]
  - [48.0, 16.0, 50.0, 17.0]    # a table in room 14
