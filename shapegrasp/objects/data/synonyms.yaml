# Which part labels count as naming a ground-truth part (Part Identification metric).
# ground-truth part name -> other labels that also count. A label matches when the label
# itself, or its head noun phrase (its last words: "wooden handle" -> "handle"; the words
# before "of": "tip of the iron" -> "tip"), is the part's name or one of these; a plural
# "s" on the last word is dropped when that gives a match.
global:
  handle: [grip, handgrip, hand grip, hilt, haft, holder]
  body: [main body, cup, vessel, container, bottle body, pot]
  head: [hammer head, hammerhead, striking head]
  lens: [lenses, eyepiece, glass, glasses]
  bridge: [nose bridge, nosepiece, nose piece, frame, front frame]
  arm: [temple, temples, ear hook, earpiece, ear piece, side arm, temple arm, stem]
  "ear hook": [arm, temple, temple tip, ear piece, earpiece, hook, ear hooks, tip]
  blade: [edge, cutting edge, knife blade]
  neck: [bottle neck, bottleneck, top, spout, mouth]
  shoulder: [neck, bottle shoulder, taper]
  cork: [cap, stopper, top, lid]
  lid: [cover, top]
  knob: [lid knob, handle knob, lid handle, button, grip knob]
  stem: [stalk, stick]
  petal: [petals, blossom, bloom, flower, flower head, head, blossom head, corolla]
  center: [centre, flower center, pistil, disc, disk, bud, stigma, blossom, bloom, flower head, head, flower]
  leaf: [leaves, foliage]
  glass: [bulb, glass bulb, globe, envelope, bulb glass, glass part, neck]
  base: [screw base, cap, socket, thread, threads, threaded base, screw, metal base, contact, tip, end cap]
categories:
  screwdriver:
    shaft: [shank, rod, blade, tip, bit, metal shaft, stem]
  soldering iron:
    barrel: [shaft, tube, rod, heating element, stem, neck, metal shaft, sleeve]
    tip: [bit, nib, point, soldering tip, iron tip]
  wire cutter:
    handle: [handles, lever, levers, arm, arms]
    jaw: [jaws, blade, blades, cutting edge, cutting jaws, cutter head, head, cutter, mouth, nose]
    pivot: [joint, hinge, screw, rivet, pivot point, bolt]
  spatula:
    head: [blade, turner, flipper, paddle, spatula head, flat part, spoon]
  saucepan:
    body: [pan, pot, bowl, vessel, container]
  mug:
    handle: [loop, ear]
