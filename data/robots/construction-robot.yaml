# Wallbuilder robot description: the single source of truth for the construction robot of
# reference/000_b7c224b18d01b861.txt (5-axis pantograph cylindrical arm on a 3-axis omni
# platform with a 4-actuator levelling mechanism). SI units throughout: m, rad, s, kg, N.
# Where each number comes from: data/robots/README.md. Loaded and validated by
# motion.robot.load_robot(); the kinematic model is documented in motion/arm.py.
schema: wallbuilder/robot@1
name: construction-robot

arm:
  # arm base frame: origin on the theta1 (column) axis at the platform deck, z up.
  linkage:
    l: 0.35            # [m] short links CD = EF = OD
    L: 1.40            # [m] long links DE = CF = FG  -> k = (L + l)/l = 5.0
    pivot_r: 0.25      # [m] pivot O: radial offset from the theta1 axis
    pivot_z: 1.20      # [m] pivot O: height above the arm base frame origin
  wrist:
    d: 0.20            # [m] G -> H: pitch axis to roll flange, along the roll axis
  tool:
    offset: [0.25, 0.0, 0.0]  # [m] (g, t_s, t_a): H -> P (centre of the grasp) in the tool frame
  joints:              # order is q = [theta1, d2, d3, theta4, theta5]
    - name: theta1
      type: revolute
      min: -3.0543     # [rad] -175 deg
      max: 3.0543      # [rad] +175 deg
      v_max: 0.60      # [rad/s]
      a_max: 0.80      # [rad/s^2]
      j_max: 4.0       # [rad/s^3]
      encoder: {counts_per_rev: 8192, gear_ratio: 120.0}      # motor counts (x4), motor rev per joint rev
      drive: keb
      home: 0.0
      transmission: {stiffness: 5.0e+5, damping: 1000.0, backlash: 2.0e-5}  # [N m/rad], [N m s/rad], [rad]: slewing gearbox
    - name: d2
      type: prismatic
      min: -0.32       # [m] vertical drive of C (x k = -1.60 m at G)
      max: 0.40        # [m] (x k = +2.00 m at G): 3.6 m of wrist travel
      v_max: 0.12      # [m/s]  (0.60 m/s at G)
      a_max: 0.15      # [m/s^2] (0.75 m/s^2 at G)
      j_max: 1.0       # [m/s^3]
      encoder: {counts_per_rev: 8192, lead: 0.010}            # ball screw lead [m/rev]
      drive: keb
      home: 0.0
      transmission: {stiffness: 2.0e+8, damping: 63000.0, backlash: 4.0e-6}  # [N/m], [N s/m], [m]: ball screw, nut and bearings
    - name: d3
      type: prismatic
      min: 0.08        # [m] horizontal drive of C (G radius 0.65 m)
      max: 0.42        # [m] (G radius 2.35 m)
      v_max: 0.12      # [m/s]
      a_max: 0.15      # [m/s^2]
      j_max: 1.0       # [m/s^3]
      encoder: {counts_per_rev: 8192, lead: 0.010}
      drive: keb
      home: 0.20
      transmission: {stiffness: 2.0e+8, damping: 40000.0, backlash: 4.0e-6}  # [N/m], [N s/m], [m]
    - name: theta4
      type: revolute
      min: 0.0         # [rad] wrist pitch; beta = 90deg - alpha1 + alpha2 + theta4
      max: 5.0         # [rad] 286 deg: keeps the gripper vertical over the whole linkage range
      v_max: 1.0       # [rad/s]
      a_max: 1.5       # [rad/s^2]
      j_max: 8.0       # [rad/s^3]
      encoder: {counts_per_rev: 8192, gear_ratio: 100.0}
      drive: ls600
      home: 2.4
      transmission: {stiffness: 5.0e+5, damping: 180.0, backlash: 5.0e-5}  # [N m/rad], [N m s/rad], [rad]: pitch gearbox and belt across the linkage
    - name: theta5
      type: revolute
      min: -3.0543     # [rad] wrist roll -175 deg
      max: 3.0543      # [rad] +175 deg
      v_max: 1.5       # [rad/s]
      a_max: 2.0       # [rad/s^2]
      j_max: 10.0      # [rad/s^3]
      encoder: {counts_per_rev: 8192, gear_ratio: 80.0}
      drive: ls600
      home: 0.0
      transmission: {stiffness: 3.0e+4, damping: 8.5, backlash: 1.0e-4}  # [N m/rad], [N m s/rad], [rad]: roll gearbox
  links:               # masses [kg], centre of mass along the link [m], inertia about the COM [kg m^2]
    - {name: column,     mass: 140.0, length: 1.30, com: 0.60, inertia: [22.0, 22.0, 6.0]}
    - {name: slide_d2,   mass: 35.0,  length: 0.40, com: 0.20, inertia: [0.8, 0.8, 0.5]}
    - {name: slide_d3,   mass: 25.0,  length: 0.50, com: 0.25, inertia: [0.6, 0.6, 0.3]}
    - {name: link_OE,    mass: 16.0,  length: 1.75, com: 0.875, inertia: [0.02, 4.1, 4.1]}
    - {name: link_DC,    mass: 3.5,   length: 0.35, com: 0.175, inertia: [0.004, 0.036, 0.036]}
    - {name: link_CF,    mass: 11.0,  length: 1.40, com: 0.70, inertia: [0.01, 1.8, 1.8]}
    - {name: link_EG,    mass: 14.0,  length: 1.75, com: 0.875, inertia: [0.02, 3.6, 3.6]}
    - {name: wrist_pitch, mass: 7.0,  length: 0.20, com: 0.10, inertia: [0.02, 0.04, 0.04]}
    - {name: wrist_roll,  mass: 4.0,  length: 0.10, com: 0.05, inertia: [0.01, 0.01, 0.01]}
  payload_max: 25.0    # [kg] brick + mortar

platform:
  # platform frame: origin at the footprint centre on the floor (levelling at nominal stroke),
  # x forward, z up.
  length: 1.60         # [m] footprint along x
  width: 1.20          # [m] footprint along y
  height: 0.55         # [m] deck height above the floor
  mass: 650.0          # [kg] chassis, batteries, controllers (without arm)
  inertia: [95.0, 160.0, 210.0]  # [kg m^2] about the COM (x, y, z)
  com: [0.0, 0.0, 0.30]          # [m] in the platform frame
  arm_base: [0.30, 0.0, 0.55, 0.0]  # [m, m, m, rad] arm base frame in the platform frame (x, y, z, yaw)
  wheels:
    radius: 0.10       # [m] omni wheel
    width: 0.08        # [m]
    positions:         # [m] wheel contact points in the platform frame
      front_left:  [0.62, 0.45]
      front_right: [0.62, -0.45]
      rear_left:   [-0.62, 0.45]
      rear_right:  [-0.62, -0.45]
    driven: [front_left, rear_right]   # the diagonal pair with asynchronous motors
    loose: [front_right, rear_left]
    encoder_wheel: front_right         # the loose wheel whose angle is measured
    drive_v_max: 5.0   # [rad/s] wheel speed (0.5 m/s)
    drive_a_max: 3.0   # [rad/s^2] (0.3 m/s^2)
    drive_j_max: 15.0  # [rad/s^3]
    drive_encoder: {counts_per_rev: 8192, gear_ratio: 30.0}
    drive: keb
  steering:            # the third motor turns all four wheels through a common transmission
    min: -1.6581       # [rad] -95 deg
    max: 1.6581        # [rad] +95 deg
    v_max: 0.8         # [rad/s]
    a_max: 1.0         # [rad/s^2]
    j_max: 5.0         # [rad/s^3]
    encoder: {counts_per_rev: 8192, gear_ratio: 60.0}
    drive: keb
  v_max: 0.5           # [m/s] platform speed
  omega_max: 0.4       # [rad/s] platform yaw rate
  stop_tolerance:      # a stop is accepted within this of its planned pose (after localising,
    position: 0.010    # [m]   the vehicle drives corrections until it is); the site planner
    yaw: 0.004         # [rad] keeps the arm's reach this far inside its limits

leveling:
  actuators:           # [m] positions in the platform frame; electric ac-motor screw jacks
    front_left:  [0.70, 0.50]
    front_right: [0.70, -0.50]
    rear_left:   [-0.70, 0.50]
    rear_right:  [-0.70, -0.50]
  stroke_min: 0.0      # [m]
  stroke_max: 0.12     # [m]
  stroke_nominal: 0.06 # [m] platform frame defined at this stroke
  speed: 0.010         # [m/s]
  a_max: 0.02          # [m/s^2]
  j_max: 0.2           # [m/s^3]
  encoder: {counts_per_rev: 4096, lead: 0.005}
  drive: keb
  inclinometers:       # along the two orthogonal symmetry axes
    - {name: incl_x, axis: x, position: [0.0, 0.0, 0.30]}
    - {name: incl_y, axis: y, position: [0.0, 0.0, 0.30]}
  tolerance: 0.0005    # [rad] levelled when |roll|, |pitch| below this
  arm_moves_while_levelling: true  # the arm may start its first move while the jacks run (the
                       # deck's tilt is measured again, arm at rest, before levelling is done)

mortar_applicator:     # the nozzle the held brick's bed face passes over; it clamps onto one of
                       # these deck mounts (platform frame): the held brick's centre at mid-pass
                       # (x, y, z [m]) and the pass direction (yaw [rad])
  mounts:
    right:       [0.10, -0.75, 0.75, 0.0]     # beside the deck, right (0.78 m from the column)
    left:        [0.10, 0.75, 0.75, 0.0]
    front_right: [0.87, -0.63, 0.75, 0.733]   # front corners, pass across the radius (0.85 m)
    front_left:  [0.87, 0.63, 0.75, -0.733]
  default: right
  body: [0.10, 0.20, 0.25]  # [m] nozzle block and bracket under the held brick at mid-pass: along the
                            # pass (beyond its length), across it, height (assumed: no drawing of it)
  body_gap: 0.005           # [m] held brick's bed face to the nozzle at mid-pass

gripper:
  opening_min: 0.05    # [m] jaw opening range
  opening_max: 0.30    # [m]
  force: 400.0         # [N] clamping force
  mass: 12.0           # [kg] (part of the tool, beyond the roll flange)
  finger_length: 0.12  # [m]
  speed: 0.10          # [m/s] jaw speed
  close_time: 0.4      # [s] open -> clamp
  open_time: 0.3       # [s]

drives:                # frequency converters as speed drives (the paper compares KEB and LS-600);
                       # their internal position/PID loops are off: the position loop closes in
                       # the motion controller (control below). Sources: data/robots/README.md.
  keb:
    name: KEB COMBIVERT F5
    control: vector            # sensorless vector control: slip estimated and compensated (speed PI)
    torque_limit: 12.0         # [N m] motor side (also the V/f rated torque)
    current_limit: 9.0         # [A]
    rated_speed: 157.08        # [rad/s] motor synchronous speed at 50 Hz (4 poles): reference full scale
    rated_slip: 0.04           # [-] the motor's slip at rated torque (compensated by vector control)
    speed_loop_bandwidth: 60.0 # [Hz] vector control's speed loop on the estimated speed
    delay: 0.0015              # [s] command -> torque dead time
    reference_bits: 14         # [bit] speed reference resolution over +-rated_speed
    reference_period: 0.001    # [s] the converter samples its speed reference this often
    rotor_inertia: 0.00025     # [kg m^2] the servo motor's rotor (reflected through the gear / screw; sim)
  ls600:
    name: LS 600
    control: v_f               # V/f (scalar) control: no speed feedback, the rotor slips under load
    torque_limit: 12.0
    current_limit: 9.0
    rated_speed: 157.08
    rated_slip: 0.04
    speed_loop_bandwidth: 15.0 # [Hz] unused with v_f (no speed loop); kept for a vector-mode set-up
    delay: 0.006
    reference_bits: 10         # [bit] 10-bit analog input
    reference_period: 0.004    # [s] analog input scanned every 4 ms
    rotor_inertia: 0.00025     # [kg m^2] same motors as with the KEB converters

sensors:
  laser:
    range_noise_std: 0.003     # [m]
    bearing_noise_std: 0.0017  # [rad] 0.1 deg
    max_range: 30.0            # [m]
    mount: [-0.70, 0.0, 1.00]  # [m] in the platform frame (mount height 1.00 m)
    scan_rate: 10.0            # [Hz] 360 deg planar sweep
  encoders:
    counts_per_rev: 8192       # [counts/rev] motor encoders (2048 lines, x4)
    odometry_counts_per_rev: 8192
    odometry_wheel_radius: 0.10  # [m] the loose encoder wheel
  inclinometer:
    noise_std: 0.00005         # [rad]
    range: 0.26                # [rad] +-15 deg
    bandwidth: 5.0             # [Hz]
  limit_switches:
    repeatability: 0.00002     # [m | rad] switch trip repeatability

control:
  servo_period: 0.001          # [s] 1 kHz
  # command u = drive speed reference [joint units/s]:
  # u = kvff * qd_ref + kaff * qdd_ref + kp * e + ki * int(e) + kd * de/dt, e = q_ref - q
  groups:
    arm:
      axes: [theta1, d2, d3, theta4, theta5]
      kp:   [40.0, 50.0, 50.0, 40.0, 40.0]        # [1/s]
      ki:   [200.0, 250.0, 250.0, 150.0, 150.0]   # [1/s^2]
      kd:   [0.05, 0.05, 0.05, 0.04, 0.04]        # [-]
      kvff: [1.0, 1.0, 1.0, 1.0, 1.0]             # [-]
      kaff: [0.004, 0.004, 0.004, 0.006, 0.006]   # [s]
      following_error_limit: [0.005, 0.002, 0.002, 0.01, 0.01]  # [rad | m]
      in_position: [0.00002, 0.00002, 0.00002, 0.00005, 0.00005] # [rad | m] settled band
    vehicle:
      axes: [drive_front_left, drive_rear_right, steering]
      kp:   [20.0, 20.0, 30.0]
      ki:   [50.0, 50.0, 100.0]
      kd:   [0.0, 0.0, 0.02]
      kvff: [1.0, 1.0, 1.0]
      kaff: [0.01, 0.01, 0.005]
      following_error_limit: [0.5, 0.5, 0.02]     # [rad] wheel / steering
      in_position: [0.01, 0.01, 0.0005]
    leveling:
      axes: [lev_front_left, lev_front_right, lev_rear_left, lev_rear_right]
      kp:   [15.0, 15.0, 15.0, 15.0]
      ki:   [30.0, 30.0, 30.0, 30.0]
      kd:   [0.0, 0.0, 0.0, 0.0]
      kvff: [1.0, 1.0, 1.0, 1.0]
      kaff: [0.0, 0.0, 0.0, 0.0]
      following_error_limit: [0.003, 0.003, 0.003, 0.003]  # [m]
      in_position: [0.00005, 0.00005, 0.00005, 0.00005]
