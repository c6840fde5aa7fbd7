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
  - id: pal-de-2df-240x115x113
    name: EUR pallet 1200 x 800, de-2df-240x115x113 4 x 6 x 8 (192)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 6
    columns: 4
    layers: 8
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 120
    layer_height_mm: 113
    brick_orientation: length_x
    brick: de-2df-240x115x113
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 6 x 120 mm within the deck, 8 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-3df-240x175x113
    name: EUR pallet 1200 x 800, de-3df-240x175x113 4 x 4 x 8 (128)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 4
    columns: 4
    layers: 8
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 180
    layer_height_mm: 113
    brick_orientation: length_x
    brick: de-3df-240x175x113
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 4 x 180 mm within the deck, 8 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-10df-240x300x238
    name: EUR pallet 1200 x 800, de-10df-240x300x238 4 x 2 x 4 (32)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 2
    columns: 4
    layers: 4
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 305
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-10df-240x300x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 2 x 305 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-12df-240x365x238
    name: EUR pallet 1200 x 800, de-12df-240x365x238 4 x 2 x 4 (32)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 2
    columns: 4
    layers: 4
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 370
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-12df-240x365x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 2 x 370 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-ks-2df-240x115x113
    name: EUR pallet 1200 x 800, de-ks-2df-240x115x113 4 x 6 x 7 (168)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 6
    columns: 4
    layers: 7
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 120
    layer_height_mm: 113
    brick_orientation: length_x
    brick: de-ks-2df-240x115x113
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 6 x 120 mm within the deck, 7 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-ks-6df-240x175x238
    name: EUR pallet 1200 x 800, de-ks-6df-240x175x238 4 x 4 x 3 (48)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 4
    columns: 4
    layers: 3
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 180
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-ks-6df-240x175x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 4 x 180 mm within the deck, 3 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-ks-8df-240x240x238
    name: EUR pallet 1200 x 800, de-ks-8df-240x240x238 4 x 3 x 3 (36)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 3
    columns: 4
    layers: 3
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 245
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-ks-8df-240x240x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 3 x 245 mm within the deck, 3 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-lwc-12df-490x175x238
    name: EUR pallet 1200 x 800, de-lwc-12df-490x175x238 2 x 4 x 4 (32)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 4
    columns: 2
    layers: 4
    slot_pitch_x_mm: 495
    slot_pitch_y_mm: 180
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-lwc-12df-490x175x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 495 mm and 4 x 180 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-lwc-16df-490x240x238
    name: EUR pallet 1200 x 800, de-lwc-16df-490x240x238 2 x 3 x 4 (24)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 3
    columns: 2
    layers: 4
    slot_pitch_x_mm: 495
    slot_pitch_y_mm: 245
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-lwc-16df-490x240x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 495 mm and 3 x 245 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-lwc-20df-490x300x238
    name: EUR pallet 1200 x 800, de-lwc-20df-490x300x238 2 x 2 x 4 (16)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 2
    columns: 2
    layers: 4
    slot_pitch_x_mm: 495
    slot_pitch_y_mm: 305
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-lwc-20df-490x300x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 495 mm and 2 x 305 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-de-lwc-24df-490x365x238
    name: EUR pallet 1200 x 800, de-lwc-24df-490x365x238 2 x 2 x 4 (16)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 2
    columns: 2
    layers: 4
    slot_pitch_x_mm: 495
    slot_pitch_y_mm: 370
    layer_height_mm: 238
    brick_orientation: length_x
    brick: de-lwc-24df-490x365x238
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 495 mm and 2 x 370 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-uk-block-440x215x140
    name: EUR pallet 1200 x 800, uk-block-440x215x140 2 x 5 x 4 (40)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 5
    columns: 2
    layers: 4
    slot_pitch_x_mm: 445
    slot_pitch_y_mm: 145
    layer_height_mm: 215
    brick_orientation: length_x
    brick: uk-block-440x215x140
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 445 mm and 5 x 145 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-uk-block-440x215x215
    name: EUR pallet 1200 x 800, uk-block-440x215x215 2 x 3 x 4 (24)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 3
    columns: 2
    layers: 4
    slot_pitch_x_mm: 445
    slot_pitch_y_mm: 220
    layer_height_mm: 215
    brick_orientation: length_x
    brick: uk-block-440x215x215
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 445 mm and 3 x 220 mm within the deck, 4 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-us-cmu-397x92x194
    name: EUR pallet 1200 x 800, us-cmu-397x92x194 2 x 8 x 5 (80)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 8
    columns: 2
    layers: 5
    slot_pitch_x_mm: 401.9
    slot_pitch_y_mm: 97.1
    layer_height_mm: 193.7
    brick_orientation: length_x
    brick: us-cmu-397x92x194
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 401.9 mm and 8 x 97.1 mm within the deck, 5 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-us-cmu-397x143x194
    name: EUR pallet 1200 x 800, us-cmu-397x143x194 2 x 5 x 5 (50)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 5
    columns: 2
    layers: 5
    slot_pitch_x_mm: 401.9
    slot_pitch_y_mm: 147.9
    layer_height_mm: 193.7
    brick_orientation: length_x
    brick: us-cmu-397x143x194
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 401.9 mm and 5 x 147.9 mm within the deck, 5 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-us-cmu-397x194x194
    name: EUR pallet 1200 x 800, us-cmu-397x194x194 2 x 4 x 5 (40)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 4
    columns: 2
    layers: 5
    slot_pitch_x_mm: 401.9
    slot_pitch_y_mm: 198.7
    layer_height_mm: 193.7
    brick_orientation: length_x
    brick: us-cmu-397x194x194
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 2 x 401.9 mm and 4 x 198.7 mm within the deck, 5 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-es-perforado-240x115x50
    name: EUR pallet 1200 x 800, es-perforado-240x115x50 4 x 6 x 19 (456)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 6
    columns: 4
    layers: 19
    slot_pitch_x_mm: 245
    slot_pitch_y_mm: 120
    layer_height_mm: 50
    brick_orientation: length_x
    brick: es-perforado-240x115x50
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 4 x 245 mm and 6 x 120 mm within the deck, 19 layers, at most 1000 kg of units (assumed manufacturer's packing).
  - id: pal-es-bloque-390x190x190
    name: EUR pallet 1200 x 800, es-bloque-390x190x190 3 x 4 x 5 (60)
    length_mm: 1200
    width_mm: 800
    height_mm: 144
    mass_kg: 25
    rows: 4
    columns: 3
    layers: 5
    slot_pitch_x_mm: 395
    slot_pitch_y_mm: 195
    layer_height_mm: 190
    brick_orientation: length_x
    brick: es-bloque-390x190x190
    source: >-
      EN 13698-1 EUR pallet 1200x800x144 mm, 25 kg; pattern: 3 x 395 mm and 4 x 195 mm within the deck, 5 layers, at most 1000 kg of units (assumed manufacturer's packing).
