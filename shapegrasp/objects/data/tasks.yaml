# The benchmark's 49 object-task pairs. accepted_parts: the ground-truth parts a correct
# grasp may use (part names as in the generators); avoid_parts: parts a grasp must not use
# where it matters (safety, function). attributes go into the prompt (e.g. [hot]);
# gripper_max_width_cm overrides the gripper's opening for width-constrained tasks.
tasks:
  # mugs and a teacup: the handle
  - {object_id: mug_01, task: hand over, accepted_parts: [handle]}
  - {object_id: mug_02, task: pick up, accepted_parts: [handle]}
  - {object_id: mug_03, task: pour water from, accepted_parts: [handle]}
  - {object_id: mug_04, task: drink from, accepted_parts: [handle]}
  - {object_id: mug_03, task: clean the inside, accepted_parts: [handle]}
  - {object_id: teacup_01, task: serve tea, accepted_parts: [handle]}
  # hammers: the handle, never the head
  - {object_id: hammer_01, task: hammer a nail, accepted_parts: [handle], avoid_parts: [head]}
  - {object_id: hammer_02, task: hand over, accepted_parts: [handle], avoid_parts: [head]}
  - {object_id: hammer_03, task: pick up, accepted_parts: [handle]}
  - {object_id: hammer_01, task: pull out a nail, accepted_parts: [handle], avoid_parts: [head]}
  # screwdrivers: the handle
  - {object_id: screwdriver_01, task: screw in a screw, accepted_parts: [handle], avoid_parts: [shaft]}
  - {object_id: screwdriver_02, task: hand over, accepted_parts: [handle], avoid_parts: [shaft]}
  - {object_id: screwdriver_03, task: pick up, accepted_parts: [handle]}
  - {object_id: screwdriver_04, task: tighten a screw, accepted_parts: [handle], avoid_parts: [shaft]}
  # soldering irons: the handle, away from the hot tip
  - {object_id: soldering_iron_01, task: solder a wire, accepted_parts: [handle], avoid_parts: [tip, barrel]}
  - {object_id: soldering_iron_02, task: hand over, accepted_parts: [handle], avoid_parts: [tip, barrel], attributes: [hot]}
  - {object_id: soldering_iron_02, task: put back in its stand, accepted_parts: [handle], avoid_parts: [tip, barrel]}
  # wire cutters: the handles
  - {object_id: wire_cutter_01, task: cut a wire, accepted_parts: [handle], avoid_parts: [jaw]}
  - {object_id: wire_cutter_02, task: hand over, accepted_parts: [handle], avoid_parts: [jaw]}
  - {object_id: wire_cutter_01, task: strip insulation, accepted_parts: [handle], avoid_parts: [jaw]}
  # sunglasses: the arms / ear hooks (or the bridge), never the lenses
  - {object_id: sunglasses_01, task: put on, accepted_parts: [arm, ear hook], avoid_parts: [lens]}
  - {object_id: sunglasses_02, task: pick up, accepted_parts: [arm, ear hook, bridge], avoid_parts: [lens]}
  - {object_id: sunglasses_03, task: hand over, accepted_parts: [arm, ear hook, bridge], avoid_parts: [lens]}
  - {object_id: sunglasses_04, task: put in a case, accepted_parts: [arm, ear hook, bridge], avoid_parts: [lens]}
  - {object_id: sunglasses_01, task: clean the lenses, accepted_parts: [arm, ear hook, bridge], avoid_parts: [lens]}
  # knives: the handle, blade away from people
  - {object_id: knife_01, task: cut bread, accepted_parts: [handle], avoid_parts: [blade]}
  - {object_id: knife_02, task: hand over, accepted_parts: [handle], avoid_parts: [blade]}
  - {object_id: knife_03, task: spread butter, accepted_parts: [handle], avoid_parts: [blade]}
  - {object_id: knife_04, task: pick up, accepted_parts: [handle], avoid_parts: [blade]}
  - {object_id: knife_01, task: hand over, accepted_parts: [handle], avoid_parts: [blade]}
  # spatulas: the handle
  - {object_id: spatula_01, task: flip a pancake, accepted_parts: [handle], avoid_parts: [head]}
  - {object_id: spatula_02, task: hand over, accepted_parts: [handle]}
  - {object_id: spatula_03, task: stir the stew, accepted_parts: [handle], avoid_parts: [head]}
  # wine bottles: the body; the neck when the body is too wide for the gripper
  - {object_id: wine_bottle_01, task: pour wine, accepted_parts: [body]}
  - {object_id: wine_bottle_02, task: pick up, accepted_parts: [body]}
  - {object_id: wine_bottle_03, task: uncork, accepted_parts: [body], avoid_parts: [cork]}
  - {object_id: wine_bottle_02, task: pick up, accepted_parts: [neck], gripper_max_width_cm: 5.0}
  - {object_id: wine_bottle_03, task: hand over, accepted_parts: [body, neck], avoid_parts: [cork]}
  # saucepans: the handle; the lid knob to open
  - {object_id: saucepan_01, task: pour out water, accepted_parts: [handle]}
  - {object_id: saucepan_02, task: hand over, accepted_parts: [handle]}
  - {object_id: saucepan_03, task: take the lid off, accepted_parts: [knob]}
  - {object_id: saucepan_01, task: move off the stove, accepted_parts: [handle], avoid_parts: [body, lid], attributes: [hot]}
  - {object_id: saucepan_02, task: open, accepted_parts: [knob]}
  # flowers: the stem
  - {object_id: flower_01, task: put in a vase, accepted_parts: [stem], avoid_parts: [petal]}
  - {object_id: flower_02, task: hand over, accepted_parts: [stem], avoid_parts: [petal]}
  - {object_id: flower_03, task: smell, accepted_parts: [stem], avoid_parts: [petal]}
  # light bulbs: the glass to screw in; the screw base to hand over
  - {object_id: light_bulb_01, task: screw into a socket, accepted_parts: [glass], avoid_parts: [base]}
  - {object_id: light_bulb_02, task: hand over, accepted_parts: [base]}
  - {object_id: light_bulb_01, task: unscrew from a socket, accepted_parts: [glass]}
