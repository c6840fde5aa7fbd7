# Pallet types with the stacking pattern the robot picks from. Footprint length (pallet x) and
# width (pallet y), deck height of the empty pallet, in millimetres; rows run along y, columns
# along x; slot pitches are slot centre spacings; layer_height_mm the spacing of layers (the
# brick height: bricks stacked flat, layer on layer). brick_orientation: length_x = the brick's
# length along the pallet's x. brick: the brick type the pattern is made for.
pallets:
  - id: euro-1200x800
    name: EUR pallet 1200 x 800, UK bricks 5 x 7 x 10 (350)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 7
    columns: 5
    layers: 10
    slot_pitch_x_mm: 225
    slot_pitch_y_mm: 110
    layer_height_mm: 65
    brick_orientation: length_x
    brick: uk-215x102.5x65
    source: >-
      EN 13698-1 / EPAL EUR pallet 1200x800x144 mm, 25 kg; pattern: 5 x 225 = 1125 mm and
      7 x 110 = 770 mm within the deck, 10 layers (910 kg of bricks, within the 1500 kg
      working load).
  - id: euro-1200x800-nf
    name: EUR pallet 1200 x 800, DE NF bricks 9 x 3 x 8 (216)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 3
    columns: 9
    layers: 8
    slot_pitch_x_mm: 125
    slot_pitch_y_mm: 250
    layer_height_mm: 71
    brick_orientation: length_y
    brick: de-nf-240x115x71
    source: >-
      EN 13698-1 EUR pallet; pattern 9 x 125 = 1125 mm by 3 x 250 = 750 mm, 8 layers
      (756 kg of bricks).
  - id: euro-1200x800-df
    name: EUR pallet 1200 x 800, DE DF bricks 9 x 3 x 10 (270)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 3
    columns: 9
    layers: 10
    slot_pitch_x_mm: 125
    slot_pitch_y_mm: 250
    layer_height_mm: 52
    brick_orientation: length_y
    brick: de-df-240x115x52
    source: >-
      EN 13698-1 EUR pallet; pattern 9 x 125 mm by 3 x 250 mm, 10 layers (702 kg of bricks).
  - id: euro-1200x800-us
    name: EUR pallet 1200 x 800, US modular bricks 5 x 7 x 12 (420)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 7
    columns: 5
    layers: 12
    slot_pitch_x_mm: 220
    slot_pitch_y_mm: 110
    layer_height_mm: 57.2
    brick_orientation: length_x
    brick: us-modular-194x92x57
    source: >-
      EN 13698-1 EUR pallet (US practice uses 40 x 48 in GMA pallets; the EUR pallet keeps one
      pallet family here); pattern 5 x 220 mm by 7 x 110 mm, 12 layers (798 kg).
  - id: block-1200x1000
    name: Block pallet 1200 x 1000, concrete blocks 2 x 9 x 3 (54)
    length_mm: 1200
    width_mm: 1000
    height_mm: 162
    mass_kg: 30
    rows: 9
    columns: 2
    layers: 3
    slot_pitch_x_mm: 460
    slot_pitch_y_mm: 110
    layer_height_mm: 215
    brick_orientation: length_x
    brick: block-440x215x100
    source: >-
      EN 13698-2 industrial pallet 1200x1000x162 mm; blocks on edge as laid, 2 x 460 mm by
      9 x 110 mm, 3 layers (713 kg of blocks).
