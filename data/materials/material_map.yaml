# Material names as BIM/CAD tools write them -> Wallbuilder catalogue brick ids.
# Used by kbts.importers.ifc (the wall's material / material layer names) and
# kbts.importers.dxf (an optional "material=" XDATA value). Patterns are shell-style
# (fnmatch: * any text, ? one character), matched case-insensitively against the whole
# name; the first matching row wins, so put specific rows before general ones.
# Override per upload with the importer option material_map {pattern: brick}.
mappings:
  # catalogue ids written as material names map to themselves
  - {pattern: "*uk-215x102.5x65*", brick: uk-215x102.5x65}
  - {pattern: "*de-nf-240x115x71*", brick: de-nf-240x115x71}
  - {pattern: "*de-df-240x115x52*", brick: de-df-240x115x52}
  - {pattern: "*us-modular-194x92x57*", brick: us-modular-194x92x57}
  - {pattern: "*block-440x215x100*", brick: block-440x215x100}
  # dimensions in the name (mm), the usual way BIM libraries name brick materials
  - {pattern: "*215*102*65*", brick: uk-215x102.5x65}
  - {pattern: "*240*115*71*", brick: de-nf-240x115x71}
  - {pattern: "*240*115*52*", brick: de-df-240x115x52}
  - {pattern: "*194*92*57*", brick: us-modular-194x92x57}
  - {pattern: "*7 5/8*3 5/8*2 1/4*", brick: us-modular-194x92x57}
  - {pattern: "*440*215*100*", brick: block-440x215x100}
  # format names
  - {pattern: "*normalformat*", brick: de-nf-240x115x71}
  - {pattern: "*dünnformat*", brick: de-df-240x115x52}
  - {pattern: "*duennformat*", brick: de-df-240x115x52}
  - {pattern: "*modular*brick*", brick: us-modular-194x92x57}
  - {pattern: "*concrete block*", brick: block-440x215x100}
  - {pattern: "*blockwork*", brick: block-440x215x100}
  # generic masonry names: the UK standard brick
  - {pattern: "*facing brick*", brick: uk-215x102.5x65}
  - {pattern: "*common brick*", brick: uk-215x102.5x65}
  - {pattern: "*clay brick*", brick: uk-215x102.5x65}
  - {pattern: "brick*", brick: uk-215x102.5x65}
  - {pattern: "*masonry*", brick: uk-215x102.5x65}
