# marblebot-sim configuration: every parameter with its default (the original course
# setup, ../shared/reference-worlds/README.md). A config file may set any subset; an
# unknown key or a bad value is a one-line error and exit 2. See docs/sim.md.
physics:
  step: 0.004              # s, 250 Hz
  quickstep: false         # false: dWorldStep (exact); true: dWorldQuickStep
  iterations: 20           # dWorldQuickStep iterations
  gravity: 9.81            # m/s²
  erp: 0.2
  cfm: 1.0e-5
  wheel_friction: 1.0      # Coulomb mu, wheel on floor
  wall_friction: 0.3       # mu, robot against a wall
  body_friction: 0.5       # mu, chassis on floor (only when tipped)
  contact_cfm: 1.0e-5
  contact_erp: 0.2
  collision_release: 0.1   # s without wall contact before a new contact is a new collision
  grid_collider: true      # walls: the grid as one ODE geom; false: merged wall boxes
robot:
  chassis_length: 0.445    # m
  chassis_width: 0.277
  chassis_height: 0.17
  chassis_mass: 5.67       # kg
  chassis_z: 0.16          # m, centre above the floor
  wheel_radius: 0.11
  wheel_width: 0.05
  wheel_mass: 1.5
  wheel_x: 0.1             # m ahead of the robot centre
  wheel_y: 0.17            # m, half the track
  wheel_torque: 3.0        # N·m, motor dParamFMax per wheel
  caster_radius: 0.04
  caster_x: -0.2
drive:
  max_linear: 1.2          # m/s, clamp
  max_angular: 2.0         # rad/s, clamp
  reject_linear: 100.0     # beyond this a command is absurd: rejected and counted
  reject_angular: 100.0
  deadman: 0.5             # s of simulation time
  max_linear_accel: 2.0    # m/s², the motion controller's ramp (keeps the robot upright)
  max_angular_accel: 6.0   # rad/s²
odometry:
  slip_sigma: 0.01         # per-step multiplicative wheel-speed noise
  left_scale: 1.0          # systematic wheel scale errors
  right_scale: 1.0
lidar:
  enabled: true
  beams: 200
  angle_min: -2.26889      # rad
  angle_max: 2.268899
  range_min: 0.08          # m
  range_max: 10.0
  mount_x: 0.2
  mount_height: 0.4
  noise_sigma: 0.01        # m
  rate_hz: 10.0
camera:
  enabled: true
  width: 320
  height: 240
  hfov: 1.047              # rad
  mount_x: 0.2
  mount_height: 0.35
  clip_far: 100.0
  rate_hz: 10.0
timing:
  tick_period: 0.1         # s, one control period (whole physics steps)
  status_hz: 1.0           # SIM_STATUS, wall time
  lockstep_timeout: 2.0    # s wall waiting for DRIVE in lockstep, then hold the last command
  expect_timeout: 30.0     # s wall waiting for the --expect nodes' HEARTBEAT
marbles:
  start_keepout: 0.6       # m between the robot start and a marble's surface
  collect: true
