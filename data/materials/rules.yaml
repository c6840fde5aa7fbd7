# Technology rules (issue 4 §6): the knowledge the KBTS uses to set the motion and grasping
# parameters of the robot's application program. Values are SI: m, m/s, m/s^2, N, s, kg.
# applies_to: {brick: <id>, mortar: <id>}; a missing key means any. For each parameter the
# most specific applicable rule wins (brick and mortar > brick > mortar > any), then the
# higher priority. kbts.rules.resolve_rules lists every parameter with the rule that set it.
# Paper = Borangiu, Anton, Anton: "LabVIEW based control and simulation of a construction
# robot" (shared/reference/000_b7c224b18d01b861.txt).
rules:
  - id: motion-default
    name: Default motion of a brick cycle
    source: >-
      Paper §2-3: the KBTS generates trajectory type, speed and pick offsets; pick-and-place
      sequences are joint-space (coordinated, electronic gearing) while mortar application and
      placement are linear Cartesian paths (contouring). Approach/retract heights and speeds
      are assumed engineering values for a 0.2 mm-precise arm (paper §4).
    parameters:
      trajectory_transfer: blend
      trajectory_mortar: linear
      trajectory_approach: linear
      trajectory_place: linear
      trajectory_retract: linear
      approach_height: 0.10        # start of the linear descent above the target [m]
      retract_height: 0.10         # end of the linear lift above the target [m]
      approach_speed: 0.10         # linear descent until place_distance above the target [m/s]
      place_speed: 0.02            # into the mortar bed [m/s]
      retract_speed: 0.20          # [m/s]
      cartesian_acceleration: 0.5  # linear phases, before payload scaling [m/s^2]
      transfer_speed_fraction: 1.0 # of each joint's velocity limit, before payload scaling
      # (session 10, with the arm's wind-up compensation and zero calibration: 0.8 -> 1.0 gives
      # garden 240 -> 252 bricks/h (whole run), arm error max 0.074 -> 0.035 mm, placement p95
      # 0.38 / 0.39 mm, path max 0.32 / 0.28 mm; house's bricks (4 a stop) arm max 0.088 -> 0.081 mm,
      # placement p95 0.69 / 0.68, path 0.31 / 0.31; room (8 a stop) at 1.0: p95 1.61, path 0.24.
      # Session 9, uncompensated: the house missed the 0.2 mm arm target at 0.8 and 1.0 (0.228 / 0.234))
      pick_offset: [0.0, 0.0, 0.0] # tool point relative to the brick centre, brick frame [m]
      place_offset: [0.0, 0.0, 0.0]
  - id: blended-cycle
    name: Stop only where the work needs rest
    source: >-
      Issue 18: only the grip, the placement into the mortar and the release need the arm at
      rest; the transfers blend through the ends of the straight lines (paper Fig. 7, blending
      moves). The straight lines are kept where the gripper is near the pallet or the wall: a
      clearance band of 80 mm above pick and place, a 65 mm course plus 15 mm (the gripper
      clearance of gripper-clearance) so the held brick clears the laid neighbours and the
      pallet's bricks before it moves sideways (assumed). The jaws start closing in the last
      5 mm of the descent (about a tenth of the 0.4 s grip at the approach's end speed; assumed
      from pneumatic grippers' closing stroke).
    parameters:
      clearance_band: 0.08         # [m]
      grip_overlap: 0.005          # [m]
  - id: placement-stroke-at-bed-contact
    name: Press slowly only where the bed can touch the course below
    source: >-
      Issue 18 item 2 (shorter strokes where the rule allows): the placement stroke runs at
      place_speed so that the mortar bed on the held brick's bed face meets the course below
      slowly; above that the brick moves in air. The fresh bed (mortar-pass-pumped-bed's
      mortar_bed_thickness, 12 mm) is pressed to the bed joint the gauge sets (masonry-gauge,
      at least 8 mm): it first touches at most 12 - 8 = 4 mm above the place pose. Units are
      held and laid by their centres, so a unit's height deviation puts its bed face, and the
      top face of the unit under it, at most half of it off: one whole deviation between them,
      EN 771-1 T2 0.25 sqrt(h) mm (2.0 mm for the garden's 65 mm brick, 3.9 mm for a 238 mm
      unit). 1 mm more for the bed's evenness and the arm's positioning (0.2 mm):
      place_distance = bed - thinnest joint + 0.25 sqrt(h) + 1 mm (kbts.catalog.rules), 7.0 mm
      for the garden's brick (motion-default's 10 mm ran its top 3 mm in air at 0.02 m/s, 0.15 s
      a brick). A rule setting place_distance itself wins (block-handling keeps 10 mm).
    parameters:
      unit_height_tolerance_factor: 0.25   # [-] EN 771-1 T2: +-0.25 sqrt(h [mm]) mm
      place_contact_margin: 0.001          # [m]
  - id: release-overlap
    name: The retract starts while the jaws finish opening
    source: >-
      Issue 18 item 2 (overlap what can overlap), the release's counterpart of blended-cycle's
      grip_overlap: the brick lies in its bed from the release's start (the placement stroke
      ends at rest; the pads' clamping force goes as the jaws start to open), and the jaws open
      gripper-clearance's 15 mm, 7.5 mm off each face, in the description's 0.3 s open_time. The
      place retract starts from rest and covers its first 3 mm in 0.16 s at its fastest
      (lines-at-lift-limits' 0.7 m/s^2 and 4.5 m/s^3): started 0.14 s into the opening, the
      jaws stand some 3.5 mm off each face when it has risen 3 mm (opening at an even rate,
      assumed as the grip's closing is; 1.5 mm with a tenth of a second before the jaws move),
      so nothing lifts the brick from its bed. The release dwell is the opening time less that
      start (motion.pickplace.CycleParams.release_dwell); a retract generated slower has risen
      less by then.
    parameters:
      release_overlap: 0.003       # [m]
  - id: band-descent-at-lift-speed
    name: Descend through the clearance band as fast as the lift rises through it
    priority: 1                  # over motion-default's approach_speed (same specificity)
    source: >-
      Issue 18 item 2 (shorter, faster approach lines where the rule allows): the descent
      through the clearance band carries nothing into contact until its end. At the pick the
      jaws stand open gripper_clearance (15 mm) beyond the brick, so they pass down beside it
      free, and close only in the last grip_overlap of the descent, slowing to rest; at the place
      the held brick meets the mortar bed only in the last place_distance, which stays at
      place_speed (placement-rule values unchanged). So the band's descent may run at the speed
      the retract lifts through the same band (motion-default's 0.20 m/s; lines-at-lift-limits'
      0.30 m/s), ending at rest (pick) or at place_speed (place) under the lines' acceleration
      and jerk. Measured on the
      garden (first 10 bricks, wallbuilder simulate): pick_approach 1.00 -> 0.70 s,
      place_approach 0.84 -> 0.60 s; arm positioning max 0.031 -> 0.038 mm, path error max
      0.197 -> 0.196 mm, placement p95 0.170 -> 0.179 mm. With mortar-pass-pumped-bed, the whole
      garden (246 bricks): 259 -> 290 bricks/h over the cycles, 252 -> 281 over the whole run,
      cycle 13.90 -> 12.39 s (bound 13.09 -> 11.54 s), arm positioning max 0.039 -> 0.056 mm,
      path error max 0.274 -> 0.267 mm, placement p95 0.387 -> 0.380 mm.
    parameters:
      approach_speed: 0.30         # [m/s] down to place_distance above the place, to rest at the pick
                                   # (lines-at-lift-limits' retract speed; 0.20 with motion-default's)
  - id: lines-at-lift-limits
    name: The band's straight lines accelerate as far as the lift allows
    priority: 1                  # over motion-default's acceleration and retract speed (same specificity)
    source: >-
      Issue 18 item 2: the lines through the clearance band are vertical with the gripper
      vertical, so the tool's height moves with the lift d2 alone (pivot_z + k d2, k = (L + l)/l
      = 5 in the robot description; the wrist pitch follows the linkage). 0.7 m/s^2 and
      4.5 m/s^3 at the tool are 0.14 m/s^2 and 0.9 m/s^3 of d2, inside its description limits
      (0.15 m/s^2, 1.0 m/s^3); motion-default's 0.5 m/s^2 and the cycle's 2.5 m/s^3 left the
      80 mm lines ramping most of their length (0.70 s each). Heavier bricks stay scaled down by
      payload-scaling (the jerk with the acceleration). With these the lines reach
      0.30 m/s inside the band, so the retract lifts and (band-descent-at-lift-speed) the
      descent runs at 0.30 m/s; the grip force follows the acceleration (grip-friction).
      Every joint stays within its jerk limit on these lines (the lift at 0.9 of it; the wrist
      pitch, which the linkage drives unevenly, is slowed to its limit by the line generator
      where a pose close to the column would ask more: motion.cartesian.moving_line). Measured
      on the whole garden (246 bricks, wallbuilder simulate): 290 -> 302 bricks/h over the
      cycles, 281 -> 292 over the whole run, cycle mean 12.39 -> 11.92 s (p95 14.25 -> 13.79 s,
      bound 11.54 -> 11.33 s, ratio 1.073 -> 1.052), lines 0.70 / 0.70 / 0.60 / 0.70 -> 0.57 /
      0.57 / 0.50 / 0.57 s (pick approach, pick retract, place approach, place retract), arm
      positioning max 0.056 -> 0.059 mm, path error max 0.267 -> 0.271 mm, placement p95
      0.380 -> 0.388 mm. Lines faster without the jerk (0.30 m/s at 0.5 m/s^2, 2.5 m/s^3) were
      slower: their end speeds cannot be reached within the band and the blend falls back to
      lower via speeds.
    parameters:
      cartesian_acceleration: 0.7  # [m/s^2] before payload scaling
      cartesian_jerk: 4.5          # [m/s^3] before payload scaling
      retract_speed: 0.30          # [m/s]
  - id: mortar-pass-pumped-bed
    name: Mortar pass at the pump's delivery over the bed's section
    source: >-
      Issue 18 item 2 (the mortar pass at the highest speed the applicator allows): the
      applicator pumps the bed onto the held brick's bed face as it passes, so the pass may run
      as fast as the pump fills the bed: v = Q / (w t), the delivery Q over the brick's width w
      and the fresh bed's thickness t (12 mm: the thickest bed joint masonry-gauge sets, before
      the brick is pressed down). Q = 15 l/min assumed for general-purpose mortar from a small
      rotor-stator (worm) pump (such pumps deliver some 5-50 l/min; no make is chosen here):
      a 102.5 mm brick passes at 0.20 m/s, a 100 mm block at 0.21 m/s, a 115 mm brick at
      0.18 m/s. (mortar-pass-general's nozzle alone had assumed 0.10 m/s for every brick.)
      Measured on the garden (first 10 bricks, 0.20 m/s): the pass 2.15 -> 1.07 s, the
      transfers into and out of it 0.18 s longer, 0.90 s a cycle saved; at 0.30 m/s only
      0.05 s more (the swings into the pass at its speed grow as much as the pass shrinks);
      arm positioning max 0.031 -> 0.033 mm, path error max 0.197 -> 0.177 mm, placement p95
      0.170 -> 0.172 mm. Mortar-specific rules set their own delivery or speed.
    parameters:
      mortar_pump_delivery: 2.5e-4   # [m^3/s] (15 l/min)
      mortar_bed_thickness: 0.012    # [m]
  - id: mortar-pass-either-way
    name: The brick passes over the applicator in the sense with the shorter swings
    source: >-
      Issue 18 item 3 (poses that save time): the applicator pumps the bed onto the held
      brick's bed face as the face passes over its nozzle (mortar-pass-pumped-bed): the same
      bed whichever way along the pass line the brick moves, so the sense is the program's
      choice, not the mount's (the description gives the line through the mount as a yaw; the
      applicator's body is symmetric about the mid-pass). The program takes, per station and
      mount, the sense whose estimated transfers (pallet -> pass start, pass end -> wall) are
      shorter (kbts.applicator.choose_mount, named in the station's applicator choice). Measured
      on the garden's first stop (front-left mount, 8 bricks built as blended cycles): the pass
      run from the pallet's side towards the wall, against the mount's yaw, took transfer and
      transfer_place 5.32 -> 4.01 s a brick. Assumed: a nozzle with no leading or trailing
      trowel; an applicator that screeds behind its nozzle must leave this rule out.
    parameters:
      mortar_pass_either_way: true
  - id: place-turn-least
    name: Turn the held brick least between grip and release
    source: >-
      Issue 18: the vehicle's localisation error t (a few tenths of a millimetre to 2 mm at a
      stop) is in the tool's pose at the grip and again at the release; the brick, gripped t
      off, comes back turned with the gripper, and lands |(I - R) t| = 2 |t| sin(turn / 2) off:
      nothing without a turn, 2 |t| after a half turn. A brick is symmetric under a half turn
      about the vertical, so of the place pose's two half turns the one that turns the held
      brick at most 90 deg from its pallet yaw is taken where the arm reaches it (the wrist
      roll, the fastest joint, takes up the difference). Measured on the garden wall: bricks
      turned ~180 deg between pallet and wall landed 1.09 mm off on average, 0.30 mm otherwise.
    parameters:
      place_turn_limit: 1.5708     # [rad] at most a quarter turn
  - id: gripper-clearance
    name: Gripper opens wider than the brick
    source: >-
      Assumed: jaws open 15 mm beyond the gripped dimension (the brick's width) to clear the
      brick's dimensional tolerance (EN 771-1 T2 up to about 4 mm) and neighbours on the pallet.
    parameters:
      gripper_clearance: 0.015     # gripper_opening = brick width + this [m]
  - id: grip-friction
    name: Friction grip with a safety factor
    source: >-
      Two-jaw friction grip: force = safety x m x (g + a) / (2 mu), a = vertical acceleration
      of the linear phases after payload scaling; mu = 0.4 for rubber pads on fired clay or
      concrete (conservative; dry values 0.5-0.8), safety factor 2.
    parameters:
      grip_friction_coefficient: 0.4
      grip_safety_factor: 2.0
  - id: payload-scaling
    name: Scale speed and acceleration down with the payload mass
    source: >-
      Paper §4: the robot must move with small accelerations, otherwise the structure
      vibrates. acceleration_scale = clamp((m_ref/m)^1, min_scale, 1), speed_scale =
      clamp((m_ref/m)^0.5, min_scale, 1) with m the brick mass; m_ref = 3 kg (a standard brick
      moves at full speed).
    parameters:
      payload_reference_mass: 3.0  # [kg]
      acceleration_scale_exponent: 1.0
      speed_scale_exponent: 0.5
      min_scale: 0.25
  - id: open-time
    name: Mortar may lie for the mortar type's open time
    source: >-
      The mortar type's open_time_s from the catalogue (mortars.yaml) times this factor; lower
      it in hot, dry or windy weather (site engineer's rule).
    parameters:
      open_time_factor: 1.0
  - id: mortar-pass-general
    name: Mortar pass for general-purpose mortar
    source: >-
      Paper §2: mortar is applied to the brick held in the gripper along a linear Cartesian
      path. The pass covers the brick's length (mortar_pass_length = brick length + extra);
      its speed is the pump's (mortar-pass-pumped-bed).
    parameters:
      mortar_pass_extra: 0.0       # beyond the brick's length [m]
  - id: mortar-pass-m2
    name: Mortar pass for lime-rich M2 mortar
    applies_to: {mortar: m2}
    source: >-
      Lime-rich M2 flows more readily: the pump delivers more of it, 1.2 times the
      general-purpose mortar's (the ratio the nozzle's passes had, 0.12 to 0.10 m/s; assumed
      from practice); the pass speed follows from it (mortar-pass-pumped-bed).
    parameters:
      mortar_pump_delivery: 3.0e-4   # [m^3/s] (18 l/min)
  - id: mortar-pass-m12
    name: Mortar pass for cement-rich M12 mortar
    applies_to: {mortar: m12}
    source: >-
      Cement-rich M12 is stiffer: the pump delivers less of it, 0.8 times the general-purpose
      mortar's (the ratio the nozzle's passes had, 0.08 to 0.10 m/s; assumed from practice);
      the pass speed follows from it (mortar-pass-pumped-bed).
    parameters:
      mortar_pump_delivery: 2.0e-4   # [m^3/s] (12 l/min)
  - id: mortar-pass-thin-bed
    name: Thin-bed mortar applied with a sled
    applies_to: {mortar: thin-bed}
    source: >-
      Thin-layer mortar (EN 998-2 T, 0.5-3 mm joints) is applied full-length with a notched
      sled; slower pass, 10 mm overrun so the bed reaches the brick's ends; lower approach for
      precise placement on thin joints (manufacturers' instructions, assumed values).
    parameters:
      mortar_pass_speed: 0.05
      mortar_pass_extra: 0.010
      approach_height: 0.05
      place_speed: 0.01
  - id: block-handling
    name: Heavy concrete blocks
    applies_to: {brick: block-440x215x100}
    source: >-
      A 13 kg block on a 5-axis arm: higher approach to clear the 215 mm course, slower final
      placement (assumed); payload scaling (payload-scaling) lowers speed and acceleration.
    parameters:
      approach_height: 0.15
      retract_height: 0.15
      clearance_band: 0.15         # the whole approach stays straight beside a 215 mm course
      place_distance: 0.010        # the bed may touch higher (EN 771-3 D2 +-3 mm: placement-stroke-at-bed-contact)
      place_speed: 0.01
      gripper_clearance: 0.020
  - id: block-thin-bed
    name: Blocks on thin-bed mortar
    applies_to: {brick: block-440x215x100, mortar: thin-bed}
    source: >-
      Thin joints under a heavy block leave little room: the lowest approach and the slowest
      placement (assumed; the brick- and mortar-specific rule overrides both).
    parameters:
      approach_height: 0.08
      place_speed: 0.005
