# The benchmark's object set: 38 objects in 12 categories (in the spirit of the paper's
# set, inspired by LERF-TOGO). Each object is built by the category's generator in
# shapegrasp/objects/generators.py from labelled primitive parts; dimensions and colours
# are drawn under a seed from the ranges there and the palettes here.
#
# objects[*]: id (unique, used as scene.object=<id>), category (a generator and the name
# given to the pipeline), name (optional: what a person calls this one, default the
# category), style (optional keyword options of the generator), friction (optional).

palettes:   # category -> part -> list of plausible RGB colours (0..1); <part>_finish: each
            # colour's surface material where they differ (steel vs enamel), same order
  mug:
    body: [[0.85, 0.12, 0.12], [0.95, 0.95, 0.93], [0.15, 0.35, 0.75], [0.1, 0.55, 0.3], [0.95, 0.8, 0.2]]
    handle: [[0.85, 0.7, 0.2], [0.95, 0.95, 0.93]]
  hammer:
    handle: [[0.72, 0.52, 0.3], [0.1, 0.1, 0.1], [0.85, 0.2, 0.1], [0.95, 0.75, 0.1]]
    head: [[0.35, 0.35, 0.38], [0.2, 0.2, 0.22]]
  screwdriver:
    handle: [[0.9, 0.15, 0.1], [0.1, 0.3, 0.85], [0.95, 0.8, 0.1], [0.1, 0.6, 0.2]]
    shaft: [[0.75, 0.75, 0.78]]
  soldering iron:
    handle: [[0.1, 0.1, 0.12], [0.2, 0.4, 0.8], [0.85, 0.85, 0.1]]
    barrel: [[0.78, 0.78, 0.8]]
    tip: [[0.72, 0.45, 0.2]]
  wire cutter:
    handle: [[0.9, 0.15, 0.1], [0.1, 0.3, 0.85], [0.95, 0.75, 0.1]]
    jaw: [[0.45, 0.45, 0.48]]
  sunglasses:
    frame: [[0.08, 0.08, 0.08], [0.45, 0.28, 0.12], [0.15, 0.3, 0.7], [0.85, 0.85, 0.85]]
    lens: [[0.15, 0.15, 0.2], [0.3, 0.2, 0.1], [0.2, 0.3, 0.25]]
  knife:
    handle: [[0.1, 0.1, 0.1], [0.5, 0.3, 0.15], [0.85, 0.2, 0.15]]
    blade: [[0.8, 0.8, 0.83]]
  spatula:
    handle: [[0.65, 0.45, 0.25], [0.1, 0.1, 0.1], [0.9, 0.3, 0.1]]
    head: [[0.12, 0.12, 0.12], [0.78, 0.78, 0.8], [0.85, 0.25, 0.15]]
    head_finish: [matte, metal, matte]     # nylon, stainless steel, silicone
  wine bottle:
    glass: [[0.1, 0.35, 0.15], [0.25, 0.12, 0.05], [0.12, 0.12, 0.1]]
    cork: [[0.75, 0.6, 0.4], [0.55, 0.05, 0.1]]
  saucepan:
    body: [[0.75, 0.75, 0.78], [0.2, 0.2, 0.22], [0.7, 0.15, 0.1]]
    body_finish: [metal, glossy, glossy]   # polished steel, non-stick coating, enamel
    lid: [[0.8, 0.8, 0.83], [0.6, 0.65, 0.7]]
    handle: [[0.1, 0.1, 0.1], [0.35, 0.2, 0.1]]
  flower:
    stem: [[0.2, 0.55, 0.15], [0.15, 0.45, 0.1]]
    petal: [[0.9, 0.1, 0.15], [0.98, 0.85, 0.1], [0.95, 0.5, 0.7], [0.97, 0.97, 0.95], [0.55, 0.25, 0.75]]
    center: [[0.95, 0.75, 0.1], [0.4, 0.25, 0.1]]
  light bulb:
    glass: [[0.93, 0.93, 0.88], [0.98, 0.95, 0.8]]
    base: [[0.78, 0.78, 0.8], [0.8, 0.65, 0.3]]
    contact: [[0.2, 0.2, 0.2]]

objects:
  - {id: mug_01, category: mug}
  - {id: mug_02, category: mug}
  - {id: mug_03, category: mug}
  - {id: mug_04, category: mug}
  - {id: teacup_01, category: mug, name: teacup, style: {teacup: true}}
  - {id: hammer_01, category: hammer}
  - {id: hammer_02, category: hammer}
  - {id: hammer_03, category: hammer}
  - {id: screwdriver_01, category: screwdriver}
  - {id: screwdriver_02, category: screwdriver}
  - {id: screwdriver_03, category: screwdriver}
  - {id: screwdriver_04, category: screwdriver}
  - {id: soldering_iron_01, category: soldering iron}
  - {id: soldering_iron_02, category: soldering iron}
  - {id: wire_cutter_01, category: wire cutter}
  - {id: wire_cutter_02, category: wire cutter}
  - {id: sunglasses_01, category: sunglasses}
  - {id: sunglasses_02, category: sunglasses}
  - {id: sunglasses_03, category: sunglasses}
  - {id: sunglasses_04, category: sunglasses}
  - {id: knife_01, category: knife}
  - {id: knife_02, category: knife}
  - {id: knife_03, category: knife}
  - {id: knife_04, category: knife}
  - {id: spatula_01, category: spatula}
  - {id: spatula_02, category: spatula}
  - {id: spatula_03, category: spatula}
  - {id: wine_bottle_01, category: wine bottle}
  - {id: wine_bottle_02, category: wine bottle}
  - {id: wine_bottle_03, category: wine bottle}
  - {id: saucepan_01, category: saucepan}
  - {id: saucepan_02, category: saucepan}
  - {id: saucepan_03, category: saucepan}
  - {id: flower_01, category: flower}
  - {id: flower_02, category: flower}
  - {id: flower_03, category: flower}
  - {id: light_bulb_01, category: light bulb}
  - {id: light_bulb_02, category: light bulb}
