# Masonry (trade) rules the layout applies and names in its warnings and output, beside the
# program's technology rules in rules.yaml (same format: applies_to {brick, mortar}, the most
# specific rule wins, then the higher priority). Values are SI: m, or ratios [-].
# kbts.catalog.rules.resolve_masonry reads them; a parameter no rule sets is not applied.
rules:
  - id: masonry-min-cut
    name: No piece shorter than 40 mm
    source: >-
      Site practice: a piece shorter than about 40 mm cannot be cut cleanly or bedded and
      breaks on laying. Applies beside each brick type's own min_cut_fraction (bricks.yaml,
      a quarter of the length); the larger of the two holds, except that a header course may
      start with a queen closer (half the brick's width).
    parameters:
      min_cut_length: 0.040          # [m]
  - id: masonry-gauge
    name: Bed joints 8 to 12 mm to keep gauge
    source: >-
      EN 1996-1-1 8.1.5 allows 6 to 15 mm joints in general-purpose mortar; a gauge rod sets
      the courses out with bed joints kept within 10 +/- 2 mm (BS 8000-3 / PD 6697 practice:
      gauge of four courses of 65 mm bricks = 300 mm with 10 mm joints), so that sills and
      heads land on course lines.
    parameters:
      gauge_bed_joint_min: 0.008     # [m]
      gauge_bed_joint_max: 0.012     # [m]
  - id: en1996-lap
    name: Units overlap by 0.4 x unit height or 40 mm (EN 1996-1-1 8.1.4)
    source: >-
      EN 1996-1-1:2005+A1:2012, 8.1.4.1(1): masonry units in a wall overlap on alternate
      courses by 0.4 times the unit height or 40 mm, whichever is the greater.
    parameters:
      lap_height_fraction: 0.4
      lap_min_length: 0.040          # [m]
  - id: masonry-lift
    name: At most 1.5 m of wall height a day
    source: >-
      Site practice for cement-lime mortar (BS 8000-3 / PD 6697 guidance): lay no more than
      about 1.5 m of height of a wall in one day, so the fresh mortar below is not squeezed
      out; the work is racked back at the ends of a day's lift.
    parameters:
      lift_per_day: 1.5              # [m]
  - id: movement-joints-clay
    name: Movement joints in clay brickwork at most 12 m apart, 16 mm wide
    source: >-
      PD 6697:2019 / BS EN 1996-2 guidance: vertical movement joints in clay brickwork at
      10 to 12 m spacing (up to 15 m), the first no more than half that from a corner; the
      joint's width in mm about 1.3 times the spacing in m (16 mm at 12 m), left open through
      every course for a compressible filler and sealant.
    parameters:
      movement_joint_spacing: 12.0   # [m]
      movement_joint_width: 0.016    # [m]
  - id: movement-joints-block
    name: Movement joints in concrete blockwork at most 6 m apart
    applies_to: {brick: block-440x215x100}
    source: >-
      PD 6697:2019 / BS EN 1996-2 guidance: concrete block masonry shrinks; vertical movement
      joints at about 6 m spacing, 10 mm wide.
    parameters:
      movement_joint_spacing: 6.0    # [m]
      movement_joint_width: 0.010    # [m]
  - id: free-standing-slenderness
    name: Free-standing walls limited to effective height over thickness 27
    source: >-
      EN 1996-1-1 5.5.1.4: the slenderness ratio hef/tef of a masonry wall should not exceed
      27; a wall free at its top and ends stands as a cantilever, hef = 2 h (EN 1996-1-1 5.5.1.2
      for walls free along an edge). Exposed sites need lower limits (national guidance on
      free-standing walls by wind zone): give a lower value here for them.
    parameters:
      slenderness_limit: 27.0
      free_standing_effective_height_factor: 2.0
  - id: levelling-course
    name: A levelling course of units cut to height where whole courses do not reach the storey above
    source: >-
      Site practice (DIN EN 1996-2 / DIN 4172 Massordnung im Hochbau: storey heights are set out in
      courses; where a storey height is not whole courses, the last course under the slab is a
      levelling course, Ausgleichsschicht, of units cut to height): the wall reaches the slab or
      the wall standing on it. No unit is cut lower than 40 mm (it cannot be cut cleanly or
      bedded): where the strip left is thinner, the last two courses share it, both cut.
    parameters:
      levelling_course_min_height: 0.040   # [m]
  - id: wall-ties-cavity
    name: Cavity wall ties at most 900 mm apart horizontally and 450 mm vertically, staggered
    source: >-
      Approved Document A (England, 2004+2013) section 2C / PD 6697:2019 / BS EN 845-1 ties to
      BS EN 1996-2: the leaves of a cavity wall are tied at most 900 mm apart horizontally and
      450 mm vertically (2.5 ties per m2), staggered, for cavities of 50 to 75 mm, 750 mm apart
      horizontally for wider ones (AD A gives this for 76 to 100 mm; assumed here for every wider
      cavity the ties reach); extra ties at 300 mm vertical centres within 225 mm of the reveals
      of openings, of movement joints and of free ends. Ties sit in the bed joints of both leaves,
      embedded at least 50 mm in each (62.5 mm recommended, used here); the tie is the shortest
      length of the catalogue's 200 to 300 mm that gives it in both leaves (AD A Table 5: 200 mm
      for 50-75 mm cavities ... 300 mm for 151-175 mm), so the longest reaches a 175 mm cavity.
      A tie is laid level or falling to the outer leaf: the two leaves' bed joints may differ by
      at most 10 mm where it sits (assumed: a tie's fall across the cavity), else no tie there.
    parameters:
      wall_tie_horizontal_spacing: 0.900       # [m]
      wall_tie_vertical_spacing: 0.450         # [m]
      wall_tie_wide_cavity: 0.075              # [m] wider cavities: the wide spacing
      wall_tie_wide_horizontal_spacing: 0.750  # [m]
      wall_tie_edge_distance: 0.225            # [m] extra ties within this of reveals, joints, free ends
      wall_tie_edge_vertical_spacing: 0.300    # [m]
      wall_tie_embedment: 0.0625               # [m] in each leaf
      wall_tie_lengths: [0.200, 0.225, 0.250, 0.275, 0.300]   # [m] the ties in stock (BS EN 845-1 type 2 / 4)
      wall_tie_level_tolerance: 0.010          # [m] assumed
  - id: wall-ties-veneer
    name: Veneer ties to a frame at most 600 mm apart horizontally and 450 mm vertically
    source: >-
      NHBC Standards 6.2 (timber frame) / PD 6697: a brick veneer is tied to the studs of its
      frame at most 600 mm apart horizontally (the stud centres, assumed set out from the veneer's
      start: check against the frame) and 450 mm vertically (3.7 ties per m2), with the cavity
      rule's extra ties at reveals, movement joints and free ends (wall-ties-cavity); frame ties
      are fixed to the stud, so the cavity decides no tie length here.
    parameters:
      veneer_tie_horizontal_spacing: 0.600     # [m]
      veneer_tie_vertical_spacing: 0.450       # [m]
  - id: pallet-across-wall
    name: A stop's pallet may stand across the wall it builds, the arm transferring over the masonry
    source: >-
      Site practice (assumed, issue 18): the crew sets a pallet on the far side of a wall's line
      before the wall rises there, so the arm picks over the masonry it builds; the site
      planner (kbts.pallet_place, kbts.transfer_clearance) takes such a spot only where the deck
      is clear of the wall by the vehicle's wall margin, inside the site boundary, clear of the
      stop's reflector sight lines, and every free motion over the wall (the transfer from the
      pick to the mortar pass, the return from the place to the pick) keeps the held brick's bed
      at least 10 mm above the masonry built by then (the clearance band's 15 mm over the laid
      neighbours less the blend's 2 mm dip: the free motions never run below the lower of the
      band tops they join). Bricks whose transfer would not clear it are picked from a pallet on
      the vehicle's side. Masonry standing higher than 1.2 m by the end of the stop (a crew's reach
      over it to set and tend the pallet; the arm's mortar pass stands at 0.75 m) gets no pallet
      across it; a wall not yet begun there is no wall to pick over.
    parameters:
      pallet_across_clearance: 0.010        # [m]
      pallet_across_max_wall_height: 1.2    # [m]
