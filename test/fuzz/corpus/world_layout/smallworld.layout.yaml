# smallworld: two rooms joined by one doorway. Drawn by tools/draw-worlds; see docs/worlds.md.
# Metres in the layout frame: origin at the image's lower-left corner, x east, y north.
# A room's rect is [x0, y0, x1, y1]; walls are centred on its edges (on the border the
# whole wall is inside it), so rooms that share an edge share a wall.
description: two rooms, 8 m and 6 m wide, joined by one 2 m doorway south of centre
size: [14.0, 10.0]
resolution: 0.1
wall_thickness: 0.2
rooms:
  - { label: 1, name: west room, rect: [0.0, 0.0, 8.0, 10.0] }
  - { label: 2, name: east room, rect: [8.0, 0.0, 14.0, 10.0] }
doorways:
  # `at` is the doorway's centre along the shared wall (y for a north-south wall).
  - { rooms: [1, 2], at: 3.2, width: 2.0 }
