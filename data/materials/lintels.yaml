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
