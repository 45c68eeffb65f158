# marblebot-control parameters (every field optional; these are the defaults).
engine: obstacle_goal.fll      # FuzzyLite engine; relative to this file's folder
limits:
  max_linear: 1.2              # m/s, |v| is clamped to this
  max_angular: 2.0             # rad/s, |omega| is clamped to this
goal:
  max_age: 1.0                 # s of sim time: an older GOAL (vs the scan's utime) stops the robot
  default_tolerance: 0.3       # m, when the GOAL says 0
  marble_radius: 0.5           # m, nav_goal_t has no radius; the world's marble radius
  marble_margin: 0.35          # m around the goal marble whose beams are not obstacles
scan:
  timeout: 0.5                 # s of sim time (judged by pose utime) without SCAN: deadman stop
  max_range: 5.0               # m, features saturate here
  front_half_width: 0.3        # m, the corridor ahead that "front" measures
  side_min_angle: 0.35         # rad, left sector [min, max]; right is its mirror
  side_max_angle: 1.75
pose:
  max_age: 0.5                 # s; a pose older than this at scan time is not used
channels:
  scan: SCAN
  pose: POSE_TRUTH
  goal: GOAL
  drive: DRIVE
