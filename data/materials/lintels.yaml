# Lintel types: length, height, width and minimum end bearing (each side) in millimetres, mass in kg.
# A lintel spans a clear opening of at most length - 2 x min_bearing.
lintels:
- id: uk-pc-100x65-600
  name: Prestressed concrete lintel 100 x 65 x 600 mm
  material: concrete
  length_mm: 600
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 9.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-900
  name: Prestressed concrete lintel 100 x 65 x 900 mm
  material: concrete
  length_mm: 900
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 14.0
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-1050
  name: Prestressed concrete lintel 100 x 65 x 1050 mm
  material: concrete
  length_mm: 1050
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 16.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-1200
  name: Prestressed concrete lintel 100 x 65 x 1200 mm
  material: concrete
  length_mm: 1200
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 18.7
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-1500
  name: Prestressed concrete lintel 100 x 65 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 23.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-1800
  name: Prestressed concrete lintel 100 x 65 x 1800 mm
  material: concrete
  length_mm: 1800
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 28.1
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-2100
  name: Prestressed concrete lintel 100 x 65 x 2100 mm
  material: concrete
  length_mm: 2100
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 32.8
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-2400
  name: Prestressed concrete lintel 100 x 65 x 2400 mm
  material: concrete
  length_mm: 2400
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 37.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x65-3000
  name: Prestressed concrete lintel 100 x 65 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 46.8
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-900
  name: Prestressed concrete lintel 215 x 65 x 900 mm
  material: concrete
  length_mm: 900
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 100
  mass_kg: 30.1
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-1200
  name: Prestressed concrete lintel 215 x 65 x 1200 mm
  material: concrete
  length_mm: 1200
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 100
  mass_kg: 40.2
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-1500
  name: Prestressed concrete lintel 215 x 65 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 100
  mass_kg: 50.2
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-1800
  name: Prestressed concrete lintel 215 x 65 x 1800 mm
  material: concrete
  length_mm: 1800
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 100
  mass_kg: 60.3
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-2100
  name: Prestressed concrete lintel 215 x 65 x 2100 mm
  material: concrete
  length_mm: 2100
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 70.3
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-215x65-2400
  name: Prestressed concrete lintel 215 x 65 x 2400 mm
  material: concrete
  length_mm: 2400
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 80.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-900
  name: Prestressed concrete lintel 100 x 215 x 900 mm (blockwork)
  material: concrete
  length_mm: 900
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 46.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-1200
  name: Prestressed concrete lintel 100 x 215 x 1200 mm (blockwork)
  material: concrete
  length_mm: 1200
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 61.9
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-1500
  name: Prestressed concrete lintel 100 x 215 x 1500 mm (blockwork)
  material: concrete
  length_mm: 1500
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 77.4
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-1800
  name: Prestressed concrete lintel 100 x 215 x 1800 mm (blockwork)
  material: concrete
  length_mm: 1800
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 100
  mass_kg: 92.9
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-2400
  name: Prestressed concrete lintel 100 x 215 x 2400 mm (blockwork)
  material: concrete
  length_mm: 2400
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 123.8
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-pc-100x215-3000
  name: Prestressed concrete lintel 100 x 215 x 3000 mm (blockwork)
  material: concrete
  length_mm: 3000
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 154.8
  source: Prestressed concrete lintels to BS EN 845-2, UK manufacturers' ranges (100x65 and 215x65 for brick, 100x215 for
    block, lengths in 150/300 mm steps); minimum end bearing 100 mm, 150 mm for lengths over 1800 mm (manufacturers' fixing
    guidance, NHBC Standards 6.1)
- id: uk-steel-100x150-1200
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 1200 mm
  material: steel
  length_mm: 1200
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 7.8
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-1500
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 1500 mm
  material: steel
  length_mm: 1500
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 9.8
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-1800
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 1800 mm
  material: steel
  length_mm: 1800
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 11.7
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-2100
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 2100 mm
  material: steel
  length_mm: 2100
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 13.7
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-2400
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 2400 mm
  material: steel
  length_mm: 2400
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 15.6
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-2700
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 2700 mm
  material: steel
  length_mm: 2700
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 17.6
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-3000
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 3000 mm
  material: steel
  length_mm: 3000
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 19.5
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: uk-steel-100x150-3600
  name: Galvanised steel lintel, single leaf 100 mm, 150 deep x 3600 mm
  material: steel
  length_mm: 3600
  height_mm: 150
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 23.4
  source: Galvanised steel single-leaf lintels to BS EN 845-2 (typical of UK manufacturers' ranges for a 100 mm leaf, 150
    mm deep); minimum end bearing 150 mm per manufacturers' guidance
- id: de-flachsturz-115x71-1000
  name: Flachsturz 115 x 71 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 15.0
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-1250
  name: Flachsturz 115 x 71 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 18.8
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-1500
  name: Flachsturz 115 x 71 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 22.5
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-1750
  name: Flachsturz 115 x 71 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 26.2
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-2000
  name: Flachsturz 115 x 71 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 30.0
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-2250
  name: Flachsturz 115 x 71 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 33.8
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-2500
  name: Flachsturz 115 x 71 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 37.5
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-2750
  name: Flachsturz 115 x 71 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 41.2
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-115x71-3000
  name: Flachsturz 115 x 71 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 115
  mass_kg: 45.0
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-1000
  name: Flachsturz 175 x 71 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 22.8
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-1250
  name: Flachsturz 175 x 71 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 28.5
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-1500
  name: Flachsturz 175 x 71 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 34.2
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-1750
  name: Flachsturz 175 x 71 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 39.9
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-2000
  name: Flachsturz 175 x 71 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 45.6
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-2250
  name: Flachsturz 175 x 71 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 51.3
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-2500
  name: Flachsturz 175 x 71 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 57.0
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-2750
  name: Flachsturz 175 x 71 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 62.7
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-175x71-3000
  name: Flachsturz 175 x 71 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 115
  mass_kg: 68.4
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-1000
  name: Flachsturz 240 x 71 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 31.3
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-1250
  name: Flachsturz 240 x 71 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 39.1
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-1500
  name: Flachsturz 240 x 71 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 47.0
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-1750
  name: Flachsturz 240 x 71 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 54.8
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-2000
  name: Flachsturz 240 x 71 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 62.6
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-2250
  name: Flachsturz 240 x 71 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 70.4
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-2500
  name: Flachsturz 240 x 71 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 78.2
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-2750
  name: Flachsturz 240 x 71 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 86.1
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: de-flachsturz-240x71-3000
  name: Flachsturz 240 x 71 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 115
  mass_kg: 93.9
  source: Ziegel-/KS-Flachsturz (prefabricated shallow lintel, DIN EN 845-2 with national approval), height 71 mm (NF course),
    widths 115/175/240 mm, lengths in 250 mm steps; minimum bearing (Auflagertiefe) 115 mm
- id: us-angle-89x89-914
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 914 mm
  material: steel
  length_mm: 914
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 9.8
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-1219
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 1219 mm
  material: steel
  length_mm: 1219
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 13.0
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-1524
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 1524 mm
  material: steel
  length_mm: 1524
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 16.3
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-1829
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 1829 mm
  material: steel
  length_mm: 1829
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 19.6
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-2134
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 2134 mm
  material: steel
  length_mm: 2134
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 22.8
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-2438
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 2438 mm
  material: steel
  length_mm: 2438
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 26.1
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: us-angle-89x89-3048
  name: Steel angle lintel 3-1/2 x 3-1/2 x 5/16 in, 3048 mm
  material: steel
  length_mm: 3048
  height_mm: 89
  width_mm: 89
  min_bearing_mm: 102
  mass_kg: 32.6
  source: Steel angle lintel L3-1/2 x 3-1/2 x 5/16 in (ASTM A36, 7.2 lb/ft = 10.7 kg/m) for a 4 in nominal brick leaf; minimum
    bearing 4 in (102 mm) per IRC R606.10 / TMS 402
- id: de-pc-300x238-1000
  name: Precast concrete lintel 300 x 238 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 128.5
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-1250
  name: Precast concrete lintel 300 x 238 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 160.7
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-1500
  name: Precast concrete lintel 300 x 238 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 192.8
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-1750
  name: Precast concrete lintel 300 x 238 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 224.9
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-2000
  name: Precast concrete lintel 300 x 238 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 257.0
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-2250
  name: Precast concrete lintel 300 x 238 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 289.2
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-2500
  name: Precast concrete lintel 300 x 238 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 321.3
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-2750
  name: Precast concrete lintel 300 x 238 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 353.4
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-3000
  name: Precast concrete lintel 300 x 238 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 385.6
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-3250
  name: Precast concrete lintel 300 x 238 x 3250 mm
  material: concrete
  length_mm: 3250
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 417.7
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-300x238-3500
  name: Precast concrete lintel 300 x 238 x 3500 mm
  material: concrete
  length_mm: 3500
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 115
  mass_kg: 449.8
  source: DIN EN 845-2 precast (Ziegel-U-Schale/Betonsturz) lintels 300 mm wide, one 25 cm course high; bearing 115 mm per DIN EN 1996-1-1/NA
- id: de-pc-365x238-1000
  name: Precast concrete lintel 365 x 238 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 156.4
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-1250
  name: Precast concrete lintel 365 x 238 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 195.5
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-1500
  name: Precast concrete lintel 365 x 238 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 234.5
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-1750
  name: Precast concrete lintel 365 x 238 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 273.6
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-2000
  name: Precast concrete lintel 365 x 238 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 312.7
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-2250
  name: Precast concrete lintel 365 x 238 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 351.8
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-2500
  name: Precast concrete lintel 365 x 238 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 390.9
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-2750
  name: Precast concrete lintel 365 x 238 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 430.0
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-3000
  name: Precast concrete lintel 365 x 238 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 469.1
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-3250
  name: Precast concrete lintel 365 x 238 x 3250 mm
  material: concrete
  length_mm: 3250
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 508.2
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: de-pc-365x238-3500
  name: Precast concrete lintel 365 x 238 x 3500 mm
  material: concrete
  length_mm: 3500
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 547.3
  source: DIN EN 845-2 precast lintels 365 mm wide, one 25 cm course high; bearing 115 mm
- id: us-pc-143x194-1219
  name: Precast concrete lintel 143 x 194 x 1219 mm
  material: concrete
  length_mm: 1219
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 81.2
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-143x194-1625
  name: Precast concrete lintel 143 x 194 x 1625 mm
  material: concrete
  length_mm: 1625
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 108.2
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-143x194-2031
  name: Precast concrete lintel 143 x 194 x 2031 mm
  material: concrete
  length_mm: 2031
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 135.2
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-143x194-2437
  name: Precast concrete lintel 143 x 194 x 2437 mm
  material: concrete
  length_mm: 2437
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 162.3
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-143x194-2843
  name: Precast concrete lintel 143 x 194 x 2843 mm
  material: concrete
  length_mm: 2843
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 189.3
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-143x194-3249
  name: Precast concrete lintel 143 x 194 x 3249 mm
  material: concrete
  length_mm: 3249
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 216.3
  source: ASTM C1623 / precast concrete lintels for 6 in CMU (5 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-1219
  name: Precast concrete lintel 194 x 194 x 1219 mm
  material: concrete
  length_mm: 1219
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 110.1
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-1625
  name: Precast concrete lintel 194 x 194 x 1625 mm
  material: concrete
  length_mm: 1625
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 146.8
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-2031
  name: Precast concrete lintel 194 x 194 x 2031 mm
  material: concrete
  length_mm: 2031
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 183.5
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-2437
  name: Precast concrete lintel 194 x 194 x 2437 mm
  material: concrete
  length_mm: 2437
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 220.1
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-2843
  name: Precast concrete lintel 194 x 194 x 2843 mm
  material: concrete
  length_mm: 2843
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 256.8
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: us-pc-194x194-3249
  name: Precast concrete lintel 194 x 194 x 3249 mm
  material: concrete
  length_mm: 3249
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 293.5
  source: precast concrete lintels for 8 in CMU (7 5/8 x 7 5/8 in), bearing 8 in (203 mm) per TMS 602
- id: uk-pc-140x215-1000
  name: Precast concrete lintel 140 x 215 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 100
  mass_kg: 72.2
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-1250
  name: Precast concrete lintel 140 x 215 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 100
  mass_kg: 90.3
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-1500
  name: Precast concrete lintel 140 x 215 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 100
  mass_kg: 108.4
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-1750
  name: Precast concrete lintel 140 x 215 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 100
  mass_kg: 126.4
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-2000
  name: Precast concrete lintel 140 x 215 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 144.5
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-2250
  name: Precast concrete lintel 140 x 215 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 162.5
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-2500
  name: Precast concrete lintel 140 x 215 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 180.6
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-2750
  name: Precast concrete lintel 140 x 215 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 198.7
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-3000
  name: Precast concrete lintel 140 x 215 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 216.7
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-3250
  name: Precast concrete lintel 140 x 215 x 3250 mm
  material: concrete
  length_mm: 3250
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 234.8
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: uk-pc-140x215-3500
  name: Precast concrete lintel 140 x 215 x 3500 mm
  material: concrete
  length_mm: 3500
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 252.8
  source: BS EN 845-2 prestressed concrete lintels 140 x 215 mm for 140 mm blockwork, bearing 100 mm (150 mm over 1800 mm)
- id: es-pc-190x190-1000
  name: Precast concrete lintel 190 x 190 x 1000 mm
  material: concrete
  length_mm: 1000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 86.6
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-1250
  name: Precast concrete lintel 190 x 190 x 1250 mm
  material: concrete
  length_mm: 1250
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 108.3
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-1500
  name: Precast concrete lintel 190 x 190 x 1500 mm
  material: concrete
  length_mm: 1500
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 130.0
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-1750
  name: Precast concrete lintel 190 x 190 x 1750 mm
  material: concrete
  length_mm: 1750
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 151.6
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-2000
  name: Precast concrete lintel 190 x 190 x 2000 mm
  material: concrete
  length_mm: 2000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 173.3
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-2250
  name: Precast concrete lintel 190 x 190 x 2250 mm
  material: concrete
  length_mm: 2250
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 194.9
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-2500
  name: Precast concrete lintel 190 x 190 x 2500 mm
  material: concrete
  length_mm: 2500
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 216.6
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-2750
  name: Precast concrete lintel 190 x 190 x 2750 mm
  material: concrete
  length_mm: 2750
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 238.3
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-3000
  name: Precast concrete lintel 190 x 190 x 3000 mm
  material: concrete
  length_mm: 3000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 259.9
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-3250
  name: Precast concrete lintel 190 x 190 x 3250 mm
  material: concrete
  length_mm: 3250
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 281.6
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: es-pc-190x190-3500
  name: Precast concrete lintel 190 x 190 x 3500 mm
  material: concrete
  length_mm: 3500
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 303.2
  source: UNE-EN 845-2 cargadero de hormigón for 20 cm block walls, bearing 150 mm
- id: uk-pc-100x65-3250
  name: Precast concrete lintel 100 x 65 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 50.7
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-3500
  name: Precast concrete lintel 100 x 65 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 54.6
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-3750
  name: Precast concrete lintel 100 x 65 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 58.5
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-4000
  name: Precast concrete lintel 100 x 65 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 62.4
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-4500
  name: Precast concrete lintel 100 x 65 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 70.2
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-5000
  name: Precast concrete lintel 100 x 65 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 78.0
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-5500
  name: Precast concrete lintel 100 x 65 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 85.8
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x65-6000
  name: Precast concrete lintel 100 x 65 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 65
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 93.6
  source: As uk-pc-100x65-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-3250
  name: Precast concrete lintel 100 x 215 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 167.7
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-3500
  name: Precast concrete lintel 100 x 215 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 180.6
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-3750
  name: Precast concrete lintel 100 x 215 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 193.5
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-4000
  name: Precast concrete lintel 100 x 215 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 206.4
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-4500
  name: Precast concrete lintel 100 x 215 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 232.2
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-5000
  name: Precast concrete lintel 100 x 215 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 258.0
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-5500
  name: Precast concrete lintel 100 x 215 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 283.8
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-100x215-6000
  name: Precast concrete lintel 100 x 215 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 215
  width_mm: 100
  min_bearing_mm: 150
  mass_kg: 309.6
  source: As uk-pc-100x215-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-3250
  name: Precast concrete lintel 115 x 71 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 48.8
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-3500
  name: Precast concrete lintel 115 x 71 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 52.5
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-3750
  name: Precast concrete lintel 115 x 71 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 56.2
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-4000
  name: Precast concrete lintel 115 x 71 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 60.0
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-4500
  name: Precast concrete lintel 115 x 71 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 67.5
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-5000
  name: Precast concrete lintel 115 x 71 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 75.0
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-5500
  name: Precast concrete lintel 115 x 71 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 82.5
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-115x71-6000
  name: Precast concrete lintel 115 x 71 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 71
  width_mm: 115
  min_bearing_mm: 150
  mass_kg: 90.0
  source: As de-flachsturz-115x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-3750
  name: Precast concrete lintel 140 x 215 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 270.9
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-4000
  name: Precast concrete lintel 140 x 215 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 288.9
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-4500
  name: Precast concrete lintel 140 x 215 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 325.0
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-5000
  name: Precast concrete lintel 140 x 215 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 361.1
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-5500
  name: Precast concrete lintel 140 x 215 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 397.3
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-140x215-6000
  name: Precast concrete lintel 140 x 215 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 215
  width_mm: 140
  min_bearing_mm: 150
  mass_kg: 433.4
  source: As uk-pc-140x215-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-3250
  name: Precast concrete lintel 143 x 194 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 216.4
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-3500
  name: Precast concrete lintel 143 x 194 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 233.0
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-3750
  name: Precast concrete lintel 143 x 194 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 249.7
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-4000
  name: Precast concrete lintel 143 x 194 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 266.3
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-4500
  name: Precast concrete lintel 143 x 194 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 299.6
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-5000
  name: Precast concrete lintel 143 x 194 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 332.9
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-5500
  name: Precast concrete lintel 143 x 194 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 366.2
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-143x194-6000
  name: Precast concrete lintel 143 x 194 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 194
  width_mm: 143
  min_bearing_mm: 203
  mass_kg: 399.4
  source: As us-pc-143x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-3250
  name: Precast concrete lintel 175 x 71 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 74.1
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-3500
  name: Precast concrete lintel 175 x 71 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 79.8
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-3750
  name: Precast concrete lintel 175 x 71 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 85.5
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-4000
  name: Precast concrete lintel 175 x 71 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 91.2
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-4500
  name: Precast concrete lintel 175 x 71 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 102.6
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-5000
  name: Precast concrete lintel 175 x 71 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 114.0
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-5500
  name: Precast concrete lintel 175 x 71 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 125.4
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-175x71-6000
  name: Precast concrete lintel 175 x 71 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 71
  width_mm: 175
  min_bearing_mm: 150
  mass_kg: 136.8
  source: As de-flachsturz-175x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-3750
  name: Precast concrete lintel 190 x 190 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 324.9
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-4000
  name: Precast concrete lintel 190 x 190 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 346.5
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-4500
  name: Precast concrete lintel 190 x 190 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 389.8
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-5000
  name: Precast concrete lintel 190 x 190 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 433.1
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-5500
  name: Precast concrete lintel 190 x 190 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 476.5
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: es-pc-190x190-6000
  name: Precast concrete lintel 190 x 190 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 190
  width_mm: 190
  min_bearing_mm: 150
  mass_kg: 519.8
  source: As es-pc-190x190-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-3250
  name: Precast concrete lintel 194 x 194 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 293.6
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-3500
  name: Precast concrete lintel 194 x 194 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 316.2
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-3750
  name: Precast concrete lintel 194 x 194 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 338.8
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-4000
  name: Precast concrete lintel 194 x 194 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 361.3
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-4500
  name: Precast concrete lintel 194 x 194 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 406.5
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-5000
  name: Precast concrete lintel 194 x 194 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 451.7
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-5500
  name: Precast concrete lintel 194 x 194 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 496.8
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: us-pc-194x194-6000
  name: Precast concrete lintel 194 x 194 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 194
  width_mm: 194
  min_bearing_mm: 203
  mass_kg: 542.0
  source: As us-pc-194x194-3249, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-2500
  name: Precast concrete lintel 215 x 65 x 2500 mm (long span)
  material: concrete
  length_mm: 2500
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 83.8
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-2750
  name: Precast concrete lintel 215 x 65 x 2750 mm (long span)
  material: concrete
  length_mm: 2750
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 92.1
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-3000
  name: Precast concrete lintel 215 x 65 x 3000 mm (long span)
  material: concrete
  length_mm: 3000
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 100.5
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-3250
  name: Precast concrete lintel 215 x 65 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 108.9
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-3500
  name: Precast concrete lintel 215 x 65 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 117.2
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-3750
  name: Precast concrete lintel 215 x 65 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 125.6
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-4000
  name: Precast concrete lintel 215 x 65 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 134.0
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-4500
  name: Precast concrete lintel 215 x 65 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 150.8
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-5000
  name: Precast concrete lintel 215 x 65 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 167.5
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-5500
  name: Precast concrete lintel 215 x 65 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 184.3
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: uk-pc-215x65-6000
  name: Precast concrete lintel 215 x 65 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 65
  width_mm: 215
  min_bearing_mm: 150
  mass_kg: 201.0
  source: As uk-pc-215x65-2400, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-3250
  name: Precast concrete lintel 240 x 71 x 3250 mm (long span)
  material: concrete
  length_mm: 3250
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 101.7
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-3500
  name: Precast concrete lintel 240 x 71 x 3500 mm (long span)
  material: concrete
  length_mm: 3500
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 109.5
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-3750
  name: Precast concrete lintel 240 x 71 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 117.4
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-4000
  name: Precast concrete lintel 240 x 71 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 125.2
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-4500
  name: Precast concrete lintel 240 x 71 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 140.8
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-5000
  name: Precast concrete lintel 240 x 71 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 156.5
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-5500
  name: Precast concrete lintel 240 x 71 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 172.2
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-flachsturz-240x71-6000
  name: Precast concrete lintel 240 x 71 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 71
  width_mm: 240
  min_bearing_mm: 150
  mass_kg: 187.8
  source: As de-flachsturz-240x71-3000, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-3750
  name: Precast concrete lintel 300 x 238 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 481.9
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-4000
  name: Precast concrete lintel 300 x 238 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 514.1
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-4500
  name: Precast concrete lintel 300 x 238 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 578.3
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-5000
  name: Precast concrete lintel 300 x 238 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 642.6
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-5500
  name: Precast concrete lintel 300 x 238 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 706.8
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-300x238-6000
  name: Precast concrete lintel 300 x 238 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 238
  width_mm: 300
  min_bearing_mm: 150
  mass_kg: 771.1
  source: As de-pc-300x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-3750
  name: Precast concrete lintel 365 x 238 x 3750 mm (long span)
  material: concrete
  length_mm: 3750
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 586.4
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-4000
  name: Precast concrete lintel 365 x 238 x 4000 mm (long span)
  material: concrete
  length_mm: 4000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 625.5
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-4500
  name: Precast concrete lintel 365 x 238 x 4500 mm (long span)
  material: concrete
  length_mm: 4500
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 703.7
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-5000
  name: Precast concrete lintel 365 x 238 x 5000 mm (long span)
  material: concrete
  length_mm: 5000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 781.9
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-5500
  name: Precast concrete lintel 365 x 238 x 5500 mm (long span)
  material: concrete
  length_mm: 5500
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 860.0
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
- id: de-pc-365x238-6000
  name: Precast concrete lintel 365 x 238 x 6000 mm (long span)
  material: concrete
  length_mm: 6000
  height_mm: 238
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 938.2
  source: As de-pc-365x238-3500, longer lengths of the same range to 6 m (mass pro rata); bearing at least 150 mm for long spans (manufacturers' fixing guidance).
# Lintel pairs for walls one and a half bricks thick (English bond, kbts.bond_bands). Rule: such a wall
# gets TWO LINTELS SIDE BY SIDE, one under each band (the one-brick lintel under the header band, the
# half-brick one under the stretcher band, a joint between them), listed as one item as wide as the wall
# (the layout sets it as one solid); mass: both lintels'; bearing: the larger of the two.
- id: uk-pc-pair-327x65-900
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 900 mm, a pair (uk-pc-215x65-900 and uk-pc-100x65-900 side by side)"
  material: concrete
  length_mm: 900
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 100
  mass_kg: 44.1
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-1200
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 1200 mm, a pair (uk-pc-215x65-1200 and uk-pc-100x65-1200 side by side)"
  material: concrete
  length_mm: 1200
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 100
  mass_kg: 58.9
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-1500
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 1500 mm, a pair (uk-pc-215x65-1500 and uk-pc-100x65-1500 side by side)"
  material: concrete
  length_mm: 1500
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 100
  mass_kg: 73.6
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-1800
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 1800 mm, a pair (uk-pc-215x65-1800 and uk-pc-100x65-1800 side by side)"
  material: concrete
  length_mm: 1800
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 100
  mass_kg: 88.4
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-2100
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 2100 mm, a pair (uk-pc-215x65-2100 and uk-pc-100x65-2100 side by side)"
  material: concrete
  length_mm: 2100
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 103.1
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-2400
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 2400 mm, a pair (uk-pc-215x65-2400 and uk-pc-100x65-2400 side by side)"
  material: concrete
  length_mm: 2400
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 117.8
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-3000
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 3000 mm, a pair (uk-pc-215x65-3000 and uk-pc-100x65-3000 side by side)"
  material: concrete
  length_mm: 3000
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 147.3
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-3250
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 3250 mm, a pair (uk-pc-215x65-3250 and uk-pc-100x65-3250 side by side)"
  material: concrete
  length_mm: 3250
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 159.6
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-3500
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 3500 mm, a pair (uk-pc-215x65-3500 and uk-pc-100x65-3500 side by side)"
  material: concrete
  length_mm: 3500
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 171.8
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-3750
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 3750 mm, a pair (uk-pc-215x65-3750 and uk-pc-100x65-3750 side by side)"
  material: concrete
  length_mm: 3750
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 184.1
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-4000
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 4000 mm, a pair (uk-pc-215x65-4000 and uk-pc-100x65-4000 side by side)"
  material: concrete
  length_mm: 4000
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 196.4
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-4500
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 4500 mm, a pair (uk-pc-215x65-4500 and uk-pc-100x65-4500 side by side)"
  material: concrete
  length_mm: 4500
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 221.0
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-5000
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 5000 mm, a pair (uk-pc-215x65-5000 and uk-pc-100x65-5000 side by side)"
  material: concrete
  length_mm: 5000
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 245.5
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-5500
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 5500 mm, a pair (uk-pc-215x65-5500 and uk-pc-100x65-5500 side by side)"
  material: concrete
  length_mm: 5500
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 270.1
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: uk-pc-pair-327x65-6000
  name: "Prestressed concrete lintels 215 x 65 and 100 x 65 side by side, 327.5 x 65 x 6000 mm, a pair (uk-pc-215x65-6000 and uk-pc-100x65-6000 side by side)"
  material: concrete
  length_mm: 6000
  height_mm: 65
  width_mm: 327.5
  min_bearing_mm: 150
  mass_kg: 294.6
  source: "Two prestressed concrete lintels to BS EN 845-2 side by side under a one-and-a-half-brick (327.5 mm) wall (215 + 12.5 + 100 = 327.5 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-1000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 1000 mm, a pair (de-flachsturz-240x71-1000 and de-flachsturz-115x71-1000 side by side)"
  material: concrete
  length_mm: 1000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 46.3
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-1250
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 1250 mm, a pair (de-flachsturz-240x71-1250 and de-flachsturz-115x71-1250 side by side)"
  material: concrete
  length_mm: 1250
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 57.9
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-1500
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 1500 mm, a pair (de-flachsturz-240x71-1500 and de-flachsturz-115x71-1500 side by side)"
  material: concrete
  length_mm: 1500
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 69.5
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-1750
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 1750 mm, a pair (de-flachsturz-240x71-1750 and de-flachsturz-115x71-1750 side by side)"
  material: concrete
  length_mm: 1750
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 81.0
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-2000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 2000 mm, a pair (de-flachsturz-240x71-2000 and de-flachsturz-115x71-2000 side by side)"
  material: concrete
  length_mm: 2000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 92.6
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-2250
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 2250 mm, a pair (de-flachsturz-240x71-2250 and de-flachsturz-115x71-2250 side by side)"
  material: concrete
  length_mm: 2250
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 104.2
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-2500
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 2500 mm, a pair (de-flachsturz-240x71-2500 and de-flachsturz-115x71-2500 side by side)"
  material: concrete
  length_mm: 2500
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 115.7
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-2750
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 2750 mm, a pair (de-flachsturz-240x71-2750 and de-flachsturz-115x71-2750 side by side)"
  material: concrete
  length_mm: 2750
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 127.3
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-3000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 3000 mm, a pair (de-flachsturz-240x71-3000 and de-flachsturz-115x71-3000 side by side)"
  material: concrete
  length_mm: 3000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 115
  mass_kg: 138.9
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-3250
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 3250 mm, a pair (de-flachsturz-240x71-3250 and de-flachsturz-115x71-3250 side by side)"
  material: concrete
  length_mm: 3250
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 150.5
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-3500
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 3500 mm, a pair (de-flachsturz-240x71-3500 and de-flachsturz-115x71-3500 side by side)"
  material: concrete
  length_mm: 3500
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 162.0
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-3750
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 3750 mm, a pair (de-flachsturz-240x71-3750 and de-flachsturz-115x71-3750 side by side)"
  material: concrete
  length_mm: 3750
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 173.6
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-4000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 4000 mm, a pair (de-flachsturz-240x71-4000 and de-flachsturz-115x71-4000 side by side)"
  material: concrete
  length_mm: 4000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 185.2
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-4500
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 4500 mm, a pair (de-flachsturz-240x71-4500 and de-flachsturz-115x71-4500 side by side)"
  material: concrete
  length_mm: 4500
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 208.3
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-5000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 5000 mm, a pair (de-flachsturz-240x71-5000 and de-flachsturz-115x71-5000 side by side)"
  material: concrete
  length_mm: 5000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 231.5
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-5500
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 5500 mm, a pair (de-flachsturz-240x71-5500 and de-flachsturz-115x71-5500 side by side)"
  material: concrete
  length_mm: 5500
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 254.7
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
- id: de-flachsturz-pair-365x71-6000
  name: "Flachstuerze 240 x 71 and 115 x 71 side by side, 365 x 71 x 6000 mm, a pair (de-flachsturz-240x71-6000 and de-flachsturz-115x71-6000 side by side)"
  material: concrete
  length_mm: 6000
  height_mm: 71
  width_mm: 365
  min_bearing_mm: 150
  mass_kg: 277.8
  source: "Two Ziegel-/KS-Flachstuerze side by side (Flachstuerze nebeneinander) under a 36.5 cm NF wall in English bond (240 + 10 + 115 = 365 mm); each lintel as listed under its own id"
