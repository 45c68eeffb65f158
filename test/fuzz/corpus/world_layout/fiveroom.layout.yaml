# fiveroom: the 5-room world of the seed's Q-learning test (appendix A.3):
# doorways 1-2, 2-3, 3-4, 3-5 and no others; the robot starts in room 3.
# Metres in the layout frame: origin at the image's lower-left corner, x east, y north.
description: five rooms 5-10 m across around a central room 3; start in room 3
size: [26.0, 20.0]
resolution: 0.1
wall_thickness: 0.2
rooms:
  - { label: 1, name: north-west room, rect: [0.0, 12.0, 7.0, 20.0] }
  - { label: 2, name: west room, rect: [0.0, 3.0, 9.0, 12.0] }
  - { label: 3, name: centre room, rect: [9.0, 5.0, 17.0, 15.0] }
  - { label: 4, name: east room, rect: [17.0, 8.0, 26.0, 16.0] }
  - { label: 5, name: south room, rect: [9.0, 0.0, 19.0, 5.0] }
doorways:
  - { rooms: [1, 2], at: 3.5, width: 2.0 }   # wall y = 12, centre at x = 3.5
  - { rooms: [2, 3], at: 9.5, width: 2.0 }   # wall x = 9, centre at y = 9.5
  - { rooms: [3, 4], at: 12.0, width: 2.0 }  # wall x = 17
  - { rooms: [3, 5], at: 13.0, width: 2.2 }  # wall y = 5
obstacles:
  - [3.0, 6.0, 4.0, 7.0]      # a crate in room 2
