# Brick and block types. Work sizes as laid: length (along the wall) x width (across) x height,
# in millimetres; mass per unit in kg; tolerance_mm: permitted deviation of the length either
# way; min_cut_fraction: shortest cut piece allowed, as a fraction of the length.
bricks:
  - id: uk-215x102.5x65
    name: UK standard clay brick 215 x 102.5 x 65 mm
    length_mm: 215
    width_mm: 102.5
    height_mm: 65
    mass_kg: 2.6          # frogged clay facing brick, ~1.8 kg/dm3 net; typical 2.3-3.0 kg
    tolerance_mm: 3.7     # EN 771-1 tolerance category T2: 0.25*sqrt(215) mm
    min_cut_fraction: 0.25
    source: >-
      BS EN 771-1 (clay masonry units) with the UK work size 215x102.5x65 mm
      (co-ordinating size 225x112.5x75 mm with 10 mm joints), BS 3921 / PD 6697;
      mass: typical manufacturers' data sheets (2.3-3.0 kg per brick).
  - id: de-nf-240x115x71
    name: German Normalformat (NF) brick 240 x 115 x 71 mm
    length_mm: 240
    width_mm: 115
    height_mm: 71
    mass_kg: 3.5          # solid clay brick (Vollziegel), density class 1.8: 1.96 dm3 x 1.8 kg/dm3
    tolerance_mm: 3.9     # EN 771-1 category T2: 0.25*sqrt(240) mm
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 / DIN 4172 (Massordnung im Hochbau), format NF 240x115x71 mm
      (module 1/8 m with 10 mm head and 12 mm bed joints); EN 771-1 tolerance T2;
      mass from density class 1.8.
  - id: de-df-240x115x52
    name: German Dünnformat (DF) brick 240 x 115 x 52 mm
    length_mm: 240
    width_mm: 115
    height_mm: 52
    mass_kg: 2.6          # 1.435 dm3 x 1.8 kg/dm3
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 / DIN 4172, format DF 240x115x52 mm; EN 771-1 tolerance T2;
      mass from density class 1.8.
  - id: us-modular-194x92x57
    name: US modular brick 7 5/8 x 3 5/8 x 2 1/4 in (194 x 92 x 57 mm)
    length_mm: 193.7      # 7 5/8 in
    width_mm: 92.1        # 3 5/8 in
    height_mm: 57.2       # 2 1/4 in
    mass_kg: 1.9          # cored clay brick, about 4.2 lb
    tolerance_mm: 4.0     # ASTM C216 type FBS, specified dimension over 6 to 8 in: +-5/32 in
    min_cut_fraction: 0.25
    source: >-
      ASTM C216 (facing brick), size per BIA Technical Note 10 (modular brick,
      nominal 8 x 4 x 2 2/3 in with 3/8 in joints); mass: BIA typical 4.2 lb per unit.
  - id: block-440x215x100
    name: Concrete block 440 x 215 x 100 mm (medium density)
    length_mm: 440
    width_mm: 100
    height_mm: 215
    mass_kg: 13.2         # 9.46 dm3 x 1.4 kg/dm3 (medium-density aggregate block)
    tolerance_mm: 3.0     # EN 771-3 tolerance category D2 (length +3/-5 D1; +-3 D2)
    min_cut_fraction: 0.25
    source: >-
      BS EN 771-3 (aggregate concrete masonry units), UK face size 440x215 mm,
      100 mm leaf; density 1400 kg/m3 (medium dense block data sheets: 1350-1500).
  - id: de-2df-240x115x113
    name: German 2DF clay brick 240 x 115 x 113 mm
    length_mm: 240
    width_mm: 115
    height_mm: 113
    mass_kg: 4.9
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 / DIN 4172 format 2DF 240x115x113 mm (Vollziegel/Hochlochziegel); EN 771-1 tolerance T2; mass: perforated brick of density class 1.6 (3.12 dm3 x 1.6 kg/dm3).
  - id: de-3df-240x175x113
    name: German 3DF clay brick 240 x 175 x 113 mm
    length_mm: 240
    width_mm: 175
    height_mm: 113
    mass_kg: 7.2
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 / DIN 4172 format 3DF 240x175x113 mm; EN 771-1 tolerance T2; mass: density class 1.5 (4.75 dm3).
  - id: de-10df-240x300x238
    name: German 10DF clay block 240 x 300 x 238 mm (laid across a 300 mm wall)
    length_mm: 240
    width_mm: 300
    height_mm: 238
    mass_kg: 14.6
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 Hochlochziegel 10DF 240x300x238 mm; mass: density class 0.85 (17.1 dm3).
  - id: de-12df-240x365x238
    name: German 12DF clay block 240 x 365 x 238 mm (laid across a 365 mm wall)
    length_mm: 240
    width_mm: 365
    height_mm: 238
    mass_kg: 15.3
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN 105-100 Hochlochziegel 12DF 240x365x238 mm; mass: density class 0.75 (20.8 dm3).
  - id: de-ks-2df-240x115x113
    name: German calcium-silicate KS 2DF 240 x 115 x 113 mm
    length_mm: 240
    width_mm: 115
    height_mm: 113
    mass_kg: 5.6
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN V 106 / EN 771-2 KS 2DF 240x115x113 mm; density class 1.8 (3.12 dm3).
  - id: de-ks-6df-240x175x238
    name: German calcium-silicate block KS 6DF 240 x 175 x 238 mm
    length_mm: 240
    width_mm: 175
    height_mm: 238
    mass_kg: 18.0
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN V 106 / EN 771-2 KS-L 6DF 240x175x238 mm; density class 1.8 with perforation (10 dm3).
  - id: de-ks-8df-240x240x238
    name: German calcium-silicate block KS 8DF 240 x 240 x 238 mm
    length_mm: 240
    width_mm: 240
    height_mm: 238
    mass_kg: 24.0
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      DIN V 106 / EN 771-2 KS-L 8DF 240x240x238 mm; density class 1.8 with perforation (13.7 dm3).
  - id: de-lwc-12df-490x175x238
    name: German lightweight-concrete block 12DF 490 x 175 x 238 mm
    length_mm: 490
    width_mm: 175
    height_mm: 238
    mass_kg: 18.4
    tolerance_mm: 5.5
    min_cut_fraction: 0.25
    source: >-
      DIN V 18152-100 (Vollblöcke aus Leichtbeton) 12DF 490x175x238 mm; density class 0.9 (20.4 dm3).
  - id: de-lwc-16df-490x240x238
    name: German lightweight-concrete hollow block 16DF 490 x 240 x 238 mm
    length_mm: 490
    width_mm: 240
    height_mm: 238
    mass_kg: 21.0
    tolerance_mm: 5.5
    min_cut_fraction: 0.25
    source: >-
      DIN V 18151-100 (Hohlblöcke aus Leichtbeton, Hbl) 16DF 490x240x238 mm; density class 0.75 (28 dm3).
  - id: de-lwc-20df-490x300x238
    name: German lightweight-concrete hollow block 20DF 490 x 300 x 238 mm
    length_mm: 490
    width_mm: 300
    height_mm: 238
    mass_kg: 24.5
    tolerance_mm: 5.5
    min_cut_fraction: 0.25
    source: >-
      DIN V 18151-100 (Hbl) 20DF 490x300x238 mm; density class 0.7 (35 dm3).
  - id: de-lwc-24df-490x365x238
    name: German lightweight-concrete hollow block 24DF 490 x 365 x 238 mm
    length_mm: 490
    width_mm: 365
    height_mm: 238
    mass_kg: 29.8
    tolerance_mm: 5.5
    min_cut_fraction: 0.25
    source: >-
      DIN V 18151-100 (Hbl) 24DF 490x365x238 mm; density class 0.7 (42.6 dm3).
  - id: uk-block-440x215x140
    name: UK concrete block 440 x 215 x 140 mm (medium density)
    length_mm: 440
    width_mm: 140
    height_mm: 215
    mass_kg: 18.5
    tolerance_mm: 5.2
    min_cut_fraction: 0.25
    source: >-
      BS EN 771-3, UK face size 440x215 mm, 140 mm wide; density 1400 kg/m3 (13.2 dm3).
  - id: uk-block-440x215x215
    name: UK concrete block 440 x 215 x 215 mm laid flat (medium density)
    length_mm: 440
    width_mm: 215
    height_mm: 215
    mass_kg: 28.5
    tolerance_mm: 5.2
    min_cut_fraction: 0.25
    source: >-
      BS EN 771-3, 440x215x215 mm block laid flat; 1400 kg/m3 (20.3 dm3).
  - id: us-cmu-397x92x194
    name: US 4 in CMU 15 5/8 x 3 5/8 x 7 5/8 in (397 x 92 x 194 mm)
    length_mm: 396.9
    width_mm: 92.1
    height_mm: 193.7
    mass_kg: 11.5
    tolerance_mm: 5.0
    min_cut_fraction: 0.25
    source: >-
      ASTM C90, nominal 4x8x16 in (actual 3 5/8 x 7 5/8 x 15 5/8 in); normal-weight hollow unit, about 25 lb.
  - id: us-cmu-397x143x194
    name: US 6 in CMU 15 5/8 x 5 5/8 x 7 5/8 in (397 x 143 x 194 mm)
    length_mm: 396.9
    width_mm: 142.9
    height_mm: 193.7
    mass_kg: 14.5
    tolerance_mm: 5.0
    min_cut_fraction: 0.25
    source: >-
      ASTM C90, nominal 6x8x16 in; normal-weight hollow unit, about 32 lb.
  - id: us-cmu-397x194x194
    name: US 8 in CMU 15 5/8 x 7 5/8 x 7 5/8 in (397 x 194 x 194 mm)
    length_mm: 396.9
    width_mm: 193.7
    height_mm: 193.7
    mass_kg: 17.2
    tolerance_mm: 5.0
    min_cut_fraction: 0.25
    source: >-
      ASTM C90, nominal 8x8x16 in; normal-weight hollow unit, about 38 lb.
  - id: es-perforado-240x115x50
    name: Spanish ladrillo perforado 240 x 115 x 50 mm
    length_mm: 240
    width_mm: 115
    height_mm: 50
    mass_kg: 2.1
    tolerance_mm: 3.9
    min_cut_fraction: 0.25
    source: >-
      UNE-EN 771-1 / CTE DB SE-F: ladrillo perforado 24x11.5x5 cm (formato métrico); mass: about 1.5 kg/dm3 net.
  - id: es-bloque-390x190x190
    name: Spanish concrete block 390 x 190 x 190 mm (40x20x20 nominal)
    length_mm: 390
    width_mm: 190
    height_mm: 190
    mass_kg: 15.5
    tolerance_mm: 4.9
    min_cut_fraction: 0.25
    source: >-
      UNE-EN 771-3 bloque de hormigón hueco 40x20x20 cm nominal; manufacturers' data (about 15-17 kg).
