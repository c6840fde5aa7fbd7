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
