# Mortar types. Joint ranges in millimetres, fresh density kg/m3, open time in seconds: the
# longest time a mortar bed may lie before the brick is placed on it (how far ahead the robot
# may apply mortar). Open times are conservative practice values, not values from the
# standards (EN 1015-9 measures the workable life of the batch, which is longer).
mortars:
  - id: m2
    name: General-purpose mortar M2 (designation iv, 1:2:8-9 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 15
    head_joint_min_mm: 6
    head_joint_max_mm: 15
    density_kg_m3: 1800
    open_time_s: 900
    source: >-
      BS EN 998-2 compressive strength class M2 (2 N/mm2); designation (iv) of PD 6678;
      joint thickness 6-15 mm for general-purpose mortar per EN 1996-1-1 8.1.5.
  - id: m4
    name: General-purpose mortar M4 (designation iii, 1:1:5-6 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 15
    head_joint_min_mm: 6
    head_joint_max_mm: 15
    density_kg_m3: 1900
    open_time_s: 900
    source: >-
      BS EN 998-2 class M4 (4 N/mm2); designation (iii) of PD 6678; joints 6-15 mm
      per EN 1996-1-1 8.1.5.
  - id: m6
    name: General-purpose mortar M6 (designation ii, 1:1/2:4-4.5 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 15
    head_joint_min_mm: 6
    head_joint_max_mm: 15
    density_kg_m3: 1950
    open_time_s: 720
    source: >-
      BS EN 998-2 class M6 (6 N/mm2); designation (ii) of PD 6678; joints 6-15 mm
      per EN 1996-1-1 8.1.5.
  - id: m12
    name: General-purpose mortar M12 (designation i, 1:1/4:3 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 15
    head_joint_min_mm: 6
    head_joint_max_mm: 15
    density_kg_m3: 2000
    open_time_s: 600
    source: >-
      BS EN 998-2 class M12 (12 N/mm2); designation (i) of PD 6678; joints 6-15 mm
      per EN 1996-1-1 8.1.5. Rich cement mortar stiffens fastest: shortest open time.
  - id: thin-bed
    name: Thin-layer mortar (T, M10) for precision blocks
    bed_joint_min_mm: 0.5
    bed_joint_max_mm: 3
    head_joint_min_mm: 0
    head_joint_max_mm: 3
    density_kg_m3: 1600
    open_time_s: 420
    source: >-
      BS EN 998-2 thin-layer mortar (T), joints 0.5-3 mm per EN 1996-1-1 8.1.5;
      open time: manufacturers' data sheets (about 7-10 min), taken conservatively.
  - id: us-type-n
    name: ASTM C270 type N mortar (1:1:6 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 13
    head_joint_min_mm: 6
    head_joint_max_mm: 13
    density_kg_m3: 1850
    open_time_s: 900
    source: >-
      ASTM C270 type N (750 psi), the usual mortar for brick veneer; joints 3/8 in nominal,
      1/4 to 1/2 in per TMS 602; open time as m4 (practice value).
  - id: us-type-s
    name: ASTM C270 type S mortar (1:1/2:4.5 cement:lime:sand)
    bed_joint_min_mm: 6
    bed_joint_max_mm: 13
    head_joint_min_mm: 6
    head_joint_max_mm: 13
    density_kg_m3: 1950
    open_time_s: 720
    source: >-
      ASTM C270 type S (1800 psi) for loadbearing CMU; joints 3/8 in nominal, 1/4 to
      1/2 in per TMS 602; open time as m6 (practice value).
  - id: es-m7.5
    name: Mortero de albañilería M7.5 (UNE-EN 998-2)
    bed_joint_min_mm: 8
    bed_joint_max_mm: 15
    head_joint_min_mm: 8
    head_joint_max_mm: 15
    density_kg_m3: 1900
    open_time_s: 800
    source: >-
      UNE-EN 998-2 class M7.5, the usual mortar of CTE DB SE-F for loadbearing brick
      walls; joints 10 mm nominal (8-15 mm); open time: practice value.
