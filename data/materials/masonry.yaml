# Masonry from a wall's build-up (issue 14): which material layers are masonry, and which
# catalogue unit and bond lay a masonry leaf of a given thickness. Read by
# kbts.masonry_choice (not a catalogue kind: kbts.catalog.seed skips these sections, so the leaf rules are
# `leaf_rules`, not `rules`, which would make them technology rules).
#
# materials: shell patterns (fnmatch, case-insensitive, whole name) over the material names,
# categories and layer-set names BIM tools write, in file order: the first match wins, so
# specific rows stand before general ones ("Masonry - Concrete Block" is a block, not
# cast-in-place concrete). A row is either {family: F} (masonry of family F) or
# {not_masonry: WHY} (a layer to skip, WHY said in the warning).
#
# leaf_rules: a leaf of family F, thickness_mm within the fit tolerance, is laid with brick B in
# bond X on mortar M with the given joints. Of the rules that fit, the one with the closest
# thickness wins, then the higher priority. A leaf of family "masonry" (a generic name) or
# with no material takes the default family's rules first, then any family's.
# Fit tolerance: |leaf - rule thickness| <= min(fit_tolerance_mm, fit_tolerance_fraction x leaf).
default_family: clay
fit_tolerance_mm: 10
fit_tolerance_fraction: 0.05

materials:
  # lightweight and aerated concrete are masonry units in these names (before "beton")
  - {pattern: "*leichtbeton*", family: lightweight-concrete}
  - {pattern: "*lightweight concrete*", family: lightweight-concrete}
  - {pattern: "*bims*", family: lightweight-concrete}
  - {pattern: "*porenbeton*", family: aac}
  - {pattern: "*gasbeton*", family: aac}
  - {pattern: "*aerated*", family: aac}
  - {pattern: "*aircrete*", family: aac}
  - {pattern: "*ytong*", family: aac}
  - {pattern: "*hormigón celular*", family: aac}
  # concrete masonry units before cast concrete
  - {pattern: "*concrete block*", family: concrete-block}
  - {pattern: "*concrete masonry*", family: concrete-block}
  - {pattern: "*cmu*", family: concrete-block}
  - {pattern: "*blockwork*", family: concrete-block}
  - {pattern: "*betonstein*", family: concrete-block}
  - {pattern: "*betonblock*", family: concrete-block}
  - {pattern: "*bloque*", family: concrete-block}
  - {pattern: "*parpaing*", family: concrete-block}
  - {pattern: "*block*", family: concrete-block}
  # calcium silicate
  - {pattern: "*kalksandstein*", family: calcium-silicate}
  - {pattern: "*calcium silicate*", family: calcium-silicate}
  - {pattern: "*calcium-silicate*", family: calcium-silicate}
  - {pattern: "*sand-lime*", family: calcium-silicate}
  - {pattern: "*sand lime*", family: calcium-silicate}
  - {pattern: "*silico-calcaire*", family: calcium-silicate}
  - {pattern: "ks *", family: calcium-silicate}
  - {pattern: "ks-*", family: calcium-silicate}
  # fired clay
  - {pattern: "*brick*", family: clay}
  - {pattern: "*ziegel*", family: clay}
  - {pattern: "*klinker*", family: clay}
  - {pattern: "*clinker*", family: clay}
  - {pattern: "*ladrillo*", family: clay}
  - {pattern: "*brique*", family: clay}
  - {pattern: "*mattone*", family: clay}
  - {pattern: "*baksteen*", family: clay}
  - {pattern: "*tegel*", family: clay}
  - {pattern: "*clay*", family: clay}
  - {pattern: "*terracotta*", family: clay}
  - {pattern: "*terre cuite*", family: clay}
  # generic masonry: the default family's rules first
  - {pattern: "*masonry*", family: masonry}
  - {pattern: "*mauerwerk*", family: masonry}
  - {pattern: "*maçonnerie*", family: masonry}
  - {pattern: "*maconnerie*", family: masonry}
  - {pattern: "*fábrica*", family: masonry}
  - {pattern: "*fabrica de*", family: masonry}
  - {pattern: "*muratura*", family: masonry}
  - {pattern: "*metselwerk*", family: masonry}
  # not masonry
  - {pattern: "*concrete*", not_masonry: cast-in-place concrete}
  - {pattern: "*beton*", not_masonry: cast-in-place concrete}
  - {pattern: "*hormig*", not_masonry: cast-in-place concrete}
  - {pattern: "*béton*", not_masonry: cast-in-place concrete}
  - {pattern: "*stud*", not_masonry: stud framing}
  - {pattern: "*stender*", not_masonry: stud framing}
  - {pattern: "*ständer*", not_masonry: stud framing}
  - {pattern: "*staender*", not_masonry: stud framing}
  - {pattern: "*montant*", not_masonry: stud framing}
  - {pattern: "*timber*", not_masonry: timber}
  - {pattern: "*wood*", not_masonry: timber}
  - {pattern: "*holz*", not_masonry: timber}
  - {pattern: "*madera*", not_masonry: timber}
  - {pattern: "*bois*", not_masonry: timber}
  - {pattern: "*plasterboard*", not_masonry: plasterboard}
  - {pattern: "*gypsum*", not_masonry: plasterboard}
  - {pattern: "*drywall*", not_masonry: plasterboard}
  - {pattern: "*gips*", not_masonry: plasterboard}
  - {pattern: "*yeso*", not_masonry: plasterboard}
  - {pattern: "*plâtre*", not_masonry: plasterboard}
  - {pattern: "*plaster*", not_masonry: plaster}
  - {pattern: "*putz*", not_masonry: plaster}
  - {pattern: "*render*", not_masonry: plaster}
  - {pattern: "*stucco*", not_masonry: plaster}
  - {pattern: "*enlucido*", not_masonry: plaster}
  - {pattern: "*insulation*", not_masonry: insulation}
  - {pattern: "*dämm*", not_masonry: insulation}
  - {pattern: "*daemm*", not_masonry: insulation}
  - {pattern: "*isol*", not_masonry: insulation}
  - {pattern: "*aislamiento*", not_masonry: insulation}
  - {pattern: "*wool*", not_masonry: insulation}
  - {pattern: "*batt*", not_masonry: insulation}
  - {pattern: "*eps*", not_masonry: insulation}
  - {pattern: "*xps*", not_masonry: insulation}
  - {pattern: "*air*", not_masonry: air space}
  - {pattern: "*luft*", not_masonry: air space}
  - {pattern: "*cavity*", not_masonry: air space}
  - {pattern: "*cámara*", not_masonry: air space}
  - {pattern: "*glass*", not_masonry: glazing}
  - {pattern: "*glazing*", not_masonry: glazing}
  - {pattern: "*glas*", not_masonry: glazing}
  - {pattern: "*vidrio*", not_masonry: glazing}
  - {pattern: "*curtain*", not_masonry: curtain wall}
  - {pattern: "*steel*", not_masonry: metal}
  - {pattern: "*stahl*", not_masonry: metal}
  - {pattern: "*metal*", not_masonry: metal}
  - {pattern: "*alumin*", not_masonry: metal}
  - {pattern: "*membrane*", not_masonry: membrane}
  - {pattern: "*asfalt*", not_masonry: membrane}
  - {pattern: "*asphalt*", not_masonry: membrane}
  - {pattern: "*bitum*", not_masonry: membrane}
  - {pattern: "*vapour*", not_masonry: membrane}
  - {pattern: "*vapor*", not_masonry: membrane}
  - {pattern: "*folie*", not_masonry: membrane}
  - {pattern: "*cladding*", not_masonry: cladding}
  - {pattern: "*kledning*", not_masonry: cladding}
  - {pattern: "*siding*", not_masonry: cladding}
  - {pattern: "*panel*", not_masonry: panel}
  - {pattern: "*stone*", not_masonry: natural stone}
  - {pattern: "*naturstein*", not_masonry: natural stone}

leaf_rules:
  # Germany, DIN 105 / DIN V 106 / DIN V 18151, module 1/8 m: 10 mm perpends, 12 mm beds
  - {id: de-clay-115-nf-stretcher, name: "115 mm clay leaf: NF in stretcher bond", family: clay, thickness_mm: 115,
     brick: de-nf-240x115x71, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN 4172 / DIN 105-100: half-brick wall (11.5 cm) of NF in stretcher bond, 12 mm beds (3 courses of 8.33 cm make 25 cm)"}
  - {id: de-clay-115-2df-stretcher, name: "115 mm clay leaf: 2DF in stretcher bond", family: clay, thickness_mm: 115,
     brick: de-2df-240x115x113, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 5,
     source: "DIN 4172 / DIN 105-100: 2DF 240x115x113 half-brick wall, 12.5 cm courses"}
  - {id: de-clay-175-3df-stretcher, name: "175 mm clay leaf: 3DF in stretcher bond", family: clay, thickness_mm: 175,
     brick: de-3df-240x175x113, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN 4172 / DIN 105-100: 3DF 240x175x113, 17.5 cm wall, 12.5 cm courses"}
  - {id: de-clay-240-nf-english, name: "240 mm clay wall: NF in English bond (one brick)", family: clay, thickness_mm: 240,
     brick: de-nf-240x115x71, bond: english, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN 4172 / DIN 1053-1 (now EN 1996-1-1 with NA): one-brick wall 24 cm, Blockverband (English bond) of NF"}
  - {id: de-clay-300-10df-stretcher, name: "300 mm clay wall: 10DF blocks in stretcher bond", family: clay, thickness_mm: 300,
     brick: de-10df-240x300x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN 105-100 Hochlochziegel 10DF 240x300x238 laid across the wall, 25 cm courses"}
  - {id: de-clay-365-12df-stretcher, name: "365 mm clay wall: 12DF blocks in stretcher bond", family: clay, thickness_mm: 365,
     brick: de-12df-240x365x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN 105-100 Hochlochziegel 12DF 240x365x238 laid across the wall (monolithic 36.5 cm wall), as most 36.5 cm clay walls are built today"}
  - {id: de-clay-365-nf-english-1.5, name: "365 mm clay wall: NF in English bond one and a half bricks thick", family: clay, thickness_mm: 365,
     brick: de-nf-240x115x71, bond: english, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 5,
     source: "DIN 105-100 Vollziegel NF 240x115x71, 1 1/2 Stein (240 + 10 + 115 = 365 mm), English bond in two bands (kbts.bond_bands); below the 12DF block rule, so it lays a 36.5 cm leaf when the file or the material map names NF bricks"}
  - {id: uk-clay-102-stretcher, name: "102.5 mm clay leaf: UK brick in stretcher bond", family: clay, thickness_mm: 102.5,
     brick: uk-215x102.5x65, bond: stretcher, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "BS EN 1996-1-1 / PD 6697: half-brick leaf of 215x102.5x65 in stretcher bond, 10 mm joints"}
  - {id: uk-clay-215-english, name: "215 mm clay wall: UK brick in English bond", family: clay, thickness_mm: 215,
     brick: uk-215x102.5x65, bond: english, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "PD 6697: one-brick wall 215 mm in English bond, 10 mm joints"}
  - {id: uk-clay-327-english-1.5, name: "327.5 mm clay wall: UK brick in English bond one and a half bricks thick", family: clay, thickness_mm: 327.5,
     brick: uk-215x102.5x65, bond: english, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "BS EN 771-1 brick 215x102.5x65, a 1 1/2-brick solid wall (215 + 10 + 102.5 = 327.5 mm) in English bond, two bands per course (kbts.bond_bands)"}
  - {id: us-clay-92-veneer, name: "90-100 mm US brick veneer: modular brick in running bond", family: clay, thickness_mm: 92.1,
     brick: us-modular-194x92x57, bond: stretcher, mortar: us-type-n, bed_joint_mm: 9.5, head_joint_mm: 9.5, priority: 10,
     source: "TMS 402 / BIA Technical Note 28: anchored brick veneer of modular brick (3 5/8 in) in running bond, 3/8 in joints, type N mortar"}
  - {id: es-clay-115-perforado, name: "115 mm Spanish leaf: ladrillo perforado in stretcher bond", family: clay, thickness_mm: 115,
     brick: es-perforado-240x115x50, bond: stretcher, mortar: es-m7.5, bed_joint_mm: 10, head_joint_mm: 10, priority: 3,
     source: "CTE DB SE-F / UNE-EN 771-1: medio pie (11.5 cm) of ladrillo perforado 24x11.5x5 cm"}
  - {id: es-clay-240-perforado-english, name: "240 mm Spanish wall: ladrillo perforado, un pie", family: clay, thickness_mm: 240,
     brick: es-perforado-240x115x50, bond: english, mortar: es-m7.5, bed_joint_mm: 10, head_joint_mm: 10, priority: 3,
     source: "CTE DB SE-F: un pie (24 cm) of ladrillo perforado 24x11.5x5 cm in English bond (aparejo inglés)"}
  # calcium silicate (DIN V 106 / EN 771-2)
  - {id: de-ks-115-2df-stretcher, name: "115 mm calcium-silicate leaf: KS 2DF in stretcher bond", family: calcium-silicate, thickness_mm: 115,
     brick: de-ks-2df-240x115x113, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 106 / DIN 4172: KS 2DF 240x115x113, 12.5 cm courses"}
  - {id: de-ks-175-6df-stretcher, name: "175 mm calcium-silicate wall: KS 6DF blocks in stretcher bond", family: calcium-silicate, thickness_mm: 175,
     brick: de-ks-6df-240x175x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 106: KS block 6DF 240x175x238, 25 cm courses"}
  - {id: de-ks-240-8df-stretcher, name: "240 mm calcium-silicate wall: KS 8DF blocks in stretcher bond", family: calcium-silicate, thickness_mm: 240,
     brick: de-ks-8df-240x240x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 106: KS block 8DF 240x240x238, 25 cm courses"}
  # lightweight concrete (DIN V 18151/18152)
  - {id: de-lwc-240-16df, name: "240 mm lightweight-concrete wall: 16DF blocks", family: lightweight-concrete, thickness_mm: 240,
     brick: de-lwc-16df-490x240x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 18151-100 (Hohlblöcke aus Leichtbeton): 16DF 490x240x238, 25 cm courses"}
  - {id: de-lwc-300-20df, name: "300 mm lightweight-concrete wall: 20DF blocks", family: lightweight-concrete, thickness_mm: 300,
     brick: de-lwc-20df-490x300x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 18151-100: 20DF 490x300x238, 25 cm courses"}
  - {id: de-lwc-365-24df, name: "365 mm lightweight-concrete wall: 24DF blocks", family: lightweight-concrete, thickness_mm: 365,
     brick: de-lwc-24df-490x365x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 18151-100: 24DF 490x365x238, 25 cm courses"}
  - {id: de-lwc-175-12df, name: "175 mm lightweight-concrete wall: 12DF blocks", family: lightweight-concrete, thickness_mm: 175,
     brick: de-lwc-12df-490x175x238, bond: stretcher, mortar: m4, bed_joint_mm: 12, head_joint_mm: 10, priority: 10,
     source: "DIN V 18152-100 (Vollblöcke aus Leichtbeton): 12DF 490x175x238, 25 cm courses"}
  # concrete blocks (EN 771-3; ASTM C90)
  - {id: uk-block-100, name: "100 mm concrete block leaf", family: concrete-block, thickness_mm: 100,
     brick: block-440x215x100, bond: stretcher, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "BS EN 771-3 / PD 6697: 440x215x100 block leaf in stretcher bond, 10 mm joints"}
  - {id: uk-block-140, name: "140 mm concrete block wall", family: concrete-block, thickness_mm: 140,
     brick: uk-block-440x215x140, bond: stretcher, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "BS EN 771-3 / PD 6697: 440x215x140 block in stretcher bond"}
  - {id: uk-block-215, name: "215 mm concrete block wall", family: concrete-block, thickness_mm: 215,
     brick: uk-block-440x215x215, bond: stretcher, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 10,
     source: "BS EN 771-3 / PD 6697: 440x215x215 block laid flat in stretcher bond"}
  - {id: us-cmu-4in, name: "4 in CMU wall (3 5/8 in actual)", family: concrete-block, thickness_mm: 92.1,
     brick: us-cmu-397x92x194, bond: stretcher, mortar: us-type-n, bed_joint_mm: 9.5, head_joint_mm: 9.5, priority: 10,
     source: "ASTM C90 / TMS 402: 4 in nominal CMU (3 5/8 x 7 5/8 x 15 5/8 in) in running bond, 3/8 in joints"}
  - {id: us-cmu-6in, name: "6 in CMU wall (5 5/8 in actual)", family: concrete-block, thickness_mm: 142.9,
     brick: us-cmu-397x143x194, bond: stretcher, mortar: us-type-s, bed_joint_mm: 9.5, head_joint_mm: 9.5, priority: 10,
     source: "ASTM C90 / TMS 402: 6 in nominal CMU in running bond, 3/8 in joints, type S mortar"}
  - {id: us-cmu-8in, name: "8 in CMU wall (7 5/8 in actual)", family: concrete-block, thickness_mm: 193.7,
     brick: us-cmu-397x194x194, bond: stretcher, mortar: us-type-s, bed_joint_mm: 9.5, head_joint_mm: 9.5, priority: 10,
     source: "ASTM C90 / TMS 402: 8 in nominal CMU in running bond, 3/8 in joints, type S mortar"}
  - {id: es-bloque-190, name: "190 mm Spanish concrete block wall", family: concrete-block, thickness_mm: 190,
     brick: es-bloque-390x190x190, bond: stretcher, mortar: es-m7.5, bed_joint_mm: 10, head_joint_mm: 10, priority: 5,
     source: "UNE-EN 771-3: bloque de hormigón 40x20x20 cm nominal (390x190x190) in stretcher bond"}
  # aircrete (EN 771-4)
  - {id: uk-aac-100, name: "100 mm aircrete block leaf", family: aac, thickness_mm: 100,
     brick: block-440x215x100, bond: stretcher, mortar: m4, bed_joint_mm: 10, head_joint_mm: 10, priority: 1,
     source: "BS EN 771-4: 440x215x100 aircrete block on general-purpose mortar (the catalogue's 100 mm block size)"}
