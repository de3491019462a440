# Commonsense knowledge of the offline reasoner (llm=offline).
#
# categories: object name (and aliases) -> expected parts and task preferences.
#   parts.<name>: what the part looks like from above, matched softly against the graph:
#     area:       [lo, hi] share of the object's area
#     elongation: [lo, hi] aspect ratio of its shape
#     position:   end | middle  (along the object's main axis)
#     width:      narrow | wide (relative to the widest part)
#     across:     true = its long side is perpendicular to the object's main axis
#     shapes:     primitives it usually becomes (triangle, rectangle, circle, ellipse)
#     colors:     likely colours, as the 16 basic web colours the graph uses
#     largest:    true = usually the biggest part
#     required:   false = often absent (default true)
#     role:       grip (made for a hand) | function (the working end) | body | other
#     hazards:    sharp | hot | fragile | delicate  (why to avoid it)
#     heats:      true = it is the part that is hot when the object is "hot"
#     attached_to: the part it is fixed to (it should touch a node of that part)
#     several:    true = the object has more than one, apart from each other (two lenses)
#     when_task:  phrases: the part is expected only when the task mentions one of them ...
#     replaces:   ... and then in place of this part (a lid seen from above hides the pot)
#     why:        one phrase the free-form reasoning uses
#
#   A decomposition may split one part into several nodes or lose a part; the reasoner
#   chooses the labelling that explains all nodes best (see part_assignment.py), so these
#   signatures describe the whole part.
#   tasks.<task type>: part -> suitability 0..10 for the grasp; "<type>+<attribute>" applies
#     when the object has that attribute (e.g. pickup+hot). Missing types fall back to the
#     role defaults below.
#   task_phrases: extra task types only this category has (phrase lists).
#
# Values are general commonsense about these kinds of objects, not measurements of any
# particular item.
#
# Hand-over convention (as in the paper's hand-over examples): the robot holds the part made
# for a hand (the handle), keeping blades, tips and hot parts pointed away from both the robot
# and the person; a HOT drink is the exception: it is held by its body so that the person can
# take the handle.

task_types:          # phrase -> task type; the longest phrase found in the task wins
  handover: [hand over, hand it over, handover, hand-over, hand to, give, pass, offer, deliver, present]
  use: [use, cut, slice, chop, carve, hammer, nail, pound, strike, hit, drink, sip, pour, solder,
        screw, unscrew, tighten, loosen, stir, flip, scoop, serve, spread, cook, fry, write,
        measure, extend, pull out, uncork, open, snip, strip, trim, wear, put on, smell, water,
        install, plug, insert, connect, light, empty, tip, fill, top up, add, spray, mist, spritz,
        jot, draw, shine, bend, twist, brush, paint, drill, ladle, clamp, squeeze, sweep, dig, boil]
  pickup: [pick up, pick, lift, grab, grasp, hold, take, move, carry, place, put away, put down,
           relocate, fetch, bring, transport, store]
  clean: [clean, wash, wipe, dry, rinse, dust]

role_defaults:       # suitability by role when a category gives no table for the task type
  use:      {grip: 10, body: 5, function: 1, cover: 2, other: 4}
  handover: {grip: 9, body: 7, function: 3, cover: 3, other: 5}
  pickup:   {grip: 9, body: 8, function: 4, cover: 3, other: 5}
  clean:    {grip: 9, body: 5, function: 2, cover: 3, other: 4}

hazard_caps:         # the most a part with this hazard may score, per task type
  sharp:    {use: 1, pickup: 2, clean: 2, handover: 1}
  hot:      {use: 0, pickup: 0, clean: 0, handover: 0}
  fragile:  {use: 3, pickup: 4, clean: 4, handover: 4}
  delicate: {use: 2, pickup: 3, clean: 3, handover: 3}

categories:
  hammer:
    aliases: [mallet, claw hammer, sledgehammer]
    parts:
      handle: {role: grip, area: [0.35, 0.9], elongation: [3, 25], largest: true,
               colors: [maroon, olive, black, red, yellow, orange, gray, blue],
               why: "the long shaft made to be held"}
      head: {role: function, area: [0.08, 0.5], elongation: [1, 4.5], position: end, across: true,
             width: wide, colors: [gray, silver, black], shapes: [rectangle, triangle, ellipse],
             attached_to: handle, why: "the heavy striking end across the shaft"}
    tasks:
      use: {handle: 10, head: 1}
      handover: {handle: 9, head: 3}
      pickup: {handle: 9, head: 6}
      clean: {handle: 8, head: 4}

  screwdriver:
    aliases: [screw driver]
    parts:
      handle: {role: grip, area: [0.3, 0.8], elongation: [1.5, 6], width: wide, largest: true,
               colors: [red, yellow, black, blue, green, lime, maroon, olive, fuchsia],
               shapes: [rectangle, ellipse], why: "the thick grip"}
      shaft: {role: function, area: [0.05, 0.5], elongation: [4, 60], width: narrow, position: end,
              colors: [silver, gray, white, black], attached_to: handle,
              why: "the thin metal shaft ending in the tip"}
    tasks:
      use: {handle: 10, shaft: 1}
      handover: {handle: 9, shaft: 3}
      pickup: {handle: 9, shaft: 5}
      clean: {handle: 8, shaft: 3}

  soldering iron:
    aliases: [soldering pen, solder iron, soldering gun]
    parts:
      handle: {role: grip, area: [0.3, 0.85], elongation: [2, 10], width: wide, largest: true,
               colors: [blue, black, yellow, red, gray, navy, green, teal],
               why: "the insulated grip"}
      barrel: {role: function, area: [0.04, 0.4], elongation: [3, 40], width: narrow,
               colors: [silver, gray, white, black], hazards: [hot], heats: true, attached_to: handle,
               why: "the thin metal tube holding the heater, hot when the iron is on"}
      tip: {role: function, area: [0.003, 0.06], elongation: [2, 20], width: narrow, position: end,
            shapes: [triangle, rectangle, ellipse], colors: [silver, gray, olive, maroon, black],
            hazards: [hot], heats: true, required: false, attached_to: barrel,
            why: "the small pointed tip that gets hot enough to melt solder"}
    tasks:
      use: {handle: 10, barrel: 0, tip: 0}
      handover: {handle: 9, barrel: 0, tip: 0}
      pickup: {handle: 10, barrel: 0, tip: 0}
      clean: {handle: 9, barrel: 0, tip: 0}

  wire cutter:
    aliases: [wire cutters, side cutter, diagonal cutter, cutting pliers, pliers, snips]
    parts:
      handle: {role: grip, area: [0.1, 0.85], elongation: [2, 12], several: true,
               colors: [red, blue, yellow, black, green, lime, orange, fuchsia],
               why: "the coated grips squeezed by the hand"}
      jaws: {role: function, area: [0.06, 0.5], elongation: [1, 3.5], position: end,
             colors: [gray, silver, black, white], hazards: [sharp],
             why: "the metal cutting jaws at the pivot"}
    tasks:
      use: {handle: 10, jaws: 0}
      handover: {handle: 9, jaws: 2}
      pickup: {handle: 9, jaws: 4}
      clean: {handle: 8, jaws: 3}

  sunglasses:
    aliases: [glasses, eyeglasses, spectacles, shades]
    parts:
      lens: {role: function, area: [0.12, 0.5], elongation: [1, 2], shapes: [ellipse, circle],
             colors: [black, gray, navy, maroon, teal, olive, purple, silver], hazards: [delicate],
             several: true,
             why: "a lens that scratches and smudges"}
      bridge: {role: grip, area: [0.01, 0.12], elongation: [1, 4], position: middle, width: narrow,
               required: false, why: "the small bridge between the lenses"}
      arm: {role: grip, area: [0.03, 0.3], elongation: [3.5, 30], width: narrow, required: false,
            several: true,
            why: "a thin temple arm"}
    tasks:
      use: {arm: 9, bridge: 7, lens: 0}
      handover: {bridge: 9, arm: 8, lens: 0}
      pickup: {arm: 8, bridge: 9, lens: 1}
      clean: {arm: 9, bridge: 8, lens: 0}

  knife:
    aliases: [kitchen knife, chef knife, chef's knife, table knife, paring knife, bread knife, steak knife]
    parts:
      blade: {role: function, area: [0.3, 0.8], elongation: [2.5, 15], position: end, largest: true,
              shapes: [triangle, rectangle], colors: [silver, gray, white], hazards: [sharp],
              attached_to: handle, why: "the sharp metal blade, usually longer than the handle"}
      handle: {role: grip, area: [0.2, 0.6], elongation: [2.5, 10],
               colors: [black, maroon, olive, red, navy, blue, purple, green, yellow, teal],
               shapes: [rectangle, ellipse], why: "the handle made for the hand"}
    tasks:
      use: {handle: 10, blade: 0}
      handover: {handle: 9, blade: 0}
      pickup: {handle: 10, blade: 1}
      clean: {handle: 10, blade: 1}

  spatula:
    aliases: [turner, pancake turner, fish slice, spatula turner]
    parts:
      handle: {role: grip, area: [0.2, 0.65], elongation: [4, 25], width: narrow,
               colors: [black, red, white, gray, maroon, olive, blue], why: "the long handle"}
      head: {role: function, area: [0.25, 0.75], elongation: [1, 3], width: wide, position: end,
             colors: [black, silver, gray, white, red, blue], shapes: [rectangle, ellipse, triangle],
             attached_to: handle, why: "the broad flat blade that goes under the food"}
    tasks:
      use: {handle: 10, head: 1}
      handover: {handle: 9, head: 3}
      pickup: {handle: 9, head: 5}
      clean: {handle: 9, head: 2}

  wine bottle:
    aliases: [bottle, wine, champagne bottle, beer bottle]
    parts:
      body: {role: body, area: [0.5, 0.92], elongation: [1.5, 5], width: wide, largest: true,
             colors: [green, olive, maroon, black, teal, navy, purple, gray],
             why: "the wide body that holds the wine"}
      neck: {role: grip, area: [0.05, 0.35], elongation: [1.5, 10], width: narrow, position: end,
             colors: [green, olive, maroon, black, teal, navy, purple, gray, silver, red],
             attached_to: body, why: "the narrow neck"}
      cap: {role: other, area: [0.005, 0.08], elongation: [1, 4], width: narrow, position: end,
            required: false, colors: [silver, gray, red, maroon, black, yellow, white],
            attached_to: neck, why: "the cork or cap at the top"}
    tasks:
      use: {body: 9, neck: 6, cap: 0}
      handover: {body: 8, neck: 7, cap: 1}
      pickup: {body: 9, neck: 7, cap: 1}
      clean: {body: 8, neck: 6, cap: 2}

  saucepan:
    aliases: [pan, pot, sauce pan, frying pan, skillet, cooking pot]
    parts:
      body: {role: body, area: [0.45, 0.92], elongation: [1, 1.6], shapes: [circle, ellipse],
             largest: true, colors: [gray, silver, black, white, maroon, red, navy], heats: true,
             why: "the round pot that holds the food"}
      lid: {role: body, area: [0.45, 0.92], elongation: [1, 1.6], shapes: [circle, ellipse],
            largest: true, colors: [gray, silver, black, white, maroon, red, navy, aqua], heats: true,
            when_task: [lid, open, uncover, cover], replaces: body,
            why: "the round lid that covers the pot, all one sees of it from above"}
      handle: {role: grip, area: [0.06, 0.45], elongation: [2.5, 15], position: end,
               colors: [black, gray, maroon, silver, olive], attached_to: body,
               why: "the long handle"}
      lid knob: {role: grip, area: [0.003, 0.08], elongation: [1, 2.5], position: middle,
                 shapes: [circle, ellipse, rectangle], required: false,
                 colors: [black, gray, silver, maroon, red], why: "the small knob on the lid"}
    task_phrases:
      lid: [open the lid, lift the lid, remove the lid, take off the lid, take the lid off, uncover,
            lid, open]
    tasks:
      use: {handle: 10, body: 2, lid: 2, lid knob: 3}
      handover: {handle: 9, body: 3, lid: 3, lid knob: 2}
      pickup: {handle: 10, body: 4, lid: 3, lid knob: 2}
      clean: {handle: 9, body: 4, lid: 3, lid knob: 2}
      lid: {lid knob: 10, lid: 4, handle: 2, body: 1}

  flower:
    aliases: [rose, tulip, daisy, sunflower, flowers, bouquet]
    parts:
      blossom: {role: function, area: [0.1, 0.85], elongation: [1, 2.5], position: end,
                shapes: [circle, ellipse, triangle], hazards: [delicate],
                colors: [red, fuchsia, yellow, white, purple, maroon, navy, blue, aqua, silver],
                why: "the delicate blossom"}
      stem: {role: grip, area: [0.05, 0.7], elongation: [4, 80], width: narrow,
             colors: [green, olive, lime, teal], why: "the long green stem"}
      leaf: {role: other, area: [0.01, 0.25], elongation: [1.5, 6], required: false, several: true,
             attached_to: stem,
             colors: [green, olive, lime, teal], why: "a leaf on the stem"}
    tasks:
      use: {stem: 10, leaf: 3, blossom: 0}
      handover: {stem: 10, leaf: 3, blossom: 0}
      pickup: {stem: 10, leaf: 3, blossom: 0}
      clean: {stem: 9, leaf: 3, blossom: 0}

  measuring tape:
    aliases: [tape measure, measure tape, tape]
    parts:
      case: {role: grip, area: [0.4, 0.97], elongation: [1, 1.8], largest: true,
             shapes: [rectangle, circle, ellipse], colors: [yellow, black, gray, red, olive, silver],
             why: "the case that holds the rolled tape"}
      tape: {role: function, area: [0.02, 0.45], elongation: [3, 100], width: narrow, position: end,
             colors: [yellow, silver, white, olive, gray], hazards: [delicate], required: false,
             why: "the thin metal tape blade"}
      hook: {role: other, area: [0.002, 0.05], elongation: [1, 4], position: end, required: false,
             colors: [silver, gray, black], why: "the small end hook"}
    tasks:
      use: {case: 10, tape: 1, hook: 1}
      handover: {case: 9, tape: 1, hook: 1}
      pickup: {case: 10, tape: 1, hook: 1}
      clean: {case: 9, tape: 2, hook: 1}

  corkscrew:
    aliases: [cork screw, wine opener, bottle opener]
    parts:
      handle: {role: grip, area: [0.2, 0.75], elongation: [2, 10],
               colors: [maroon, olive, black, silver, gray, red, navy], largest: true,
               why: "the handle the hand turns and pulls"}
      worm: {role: function, area: [0.05, 0.45], elongation: [2.5, 20], width: narrow, position: end,
             colors: [silver, gray, white, black], hazards: [sharp],
             why: "the pointed metal spiral"}
    tasks:
      use: {handle: 10, worm: 0}
      handover: {handle: 8, worm: 1}
      pickup: {handle: 10, worm: 1}
      clean: {handle: 9, worm: 1}

  light bulb:
    aliases: [lightbulb, bulb, lamp bulb]
    parts:
      glass: {role: body, area: [0.45, 0.9], elongation: [1, 1.8], largest: true, width: wide,
              shapes: [circle, ellipse], colors: [white, silver, yellow, gray, aqua],
              hazards: [fragile], why: "the glass bulb"}
      base: {role: grip, area: [0.08, 0.45], elongation: [1, 2.5], width: narrow, position: end,
             shapes: [rectangle, triangle, ellipse], colors: [silver, gray, olive, yellow, white, black],
             attached_to: glass, why: "the metal screw base"}
    task_phrases:
      install: [screw in, screw it in, screw into, screw it into, install, put in, insert, unscrew,
                replace, change, fit]
    tasks:
      install: {glass: 10, base: 1}
      use: {glass: 8, base: 3}
      handover: {base: 8, glass: 4}
      pickup: {base: 8, glass: 5}
      clean: {base: 9, glass: 3}

  usb dongle:
    aliases: [usb stick, usb drive, flash drive, usb key, dongle, thumb drive, usb]
    parts:
      body: {role: grip, area: [0.45, 0.92], elongation: [1, 4.5], largest: true, width: wide,
             colors: [black, blue, gray, white, red, navy, silver, green, purple],
             why: "the plastic body"}
      plug: {role: function, area: [0.06, 0.45], elongation: [1, 3], width: narrow, position: end,
             colors: [silver, gray, white], shapes: [rectangle], hazards: [delicate], attached_to: body,
             why: "the metal connector that goes into the port"}
    tasks:
      use: {body: 10, plug: 0}
      handover: {body: 8, plug: 3}
      pickup: {body: 9, plug: 3}
      clean: {body: 8, plug: 2}

  mug:
    aliases: [coffee mug, cup, coffee cup, beer mug]
    drink: true
    parts:
      body: {role: body, area: [0.55, 0.95], elongation: [1, 1.7], largest: true, width: wide,
             shapes: [circle, ellipse, rectangle], heats: true, why: "the body that holds the drink"}
      handle: {role: grip, area: [0.03, 0.4], elongation: [1, 5], width: narrow, position: end,
               attached_to: body, why: "the loop handle on its side"}
    tasks:
      use: {handle: 10, body: 3}
      handover: {handle: 9, body: 5}
      handover+hot: {body: 8, handle: 4}
      pickup: {handle: 8, body: 7}
      pickup+hot: {handle: 10, body: 1}
      clean: {handle: 9, body: 4}

  teacup:
    aliases: [tea cup, espresso cup, cup and saucer]
    drink: true
    parts:
      body: {role: body, area: [0.5, 0.95], elongation: [1, 1.6], largest: true, width: wide,
             shapes: [circle, ellipse], hazards: [fragile], heats: true,
             why: "the thin porcelain cup body"}
      handle: {role: grip, area: [0.02, 0.35], elongation: [1, 5], width: narrow, position: end,
               attached_to: body, why: "the small handle on its side"}
    tasks:
      use: {handle: 10, body: 3}
      handover: {handle: 9, body: 4}
      handover+hot: {body: 7, handle: 5}
      pickup: {handle: 8, body: 6}
      pickup+hot: {handle: 10, body: 1}
      clean: {handle: 9, body: 3}

  # ---- the dev split's kitchen and household categories (knowledge developed on the dev split) ----
  pitcher:
    aliases: [jug, water jug, cream jug, creamer, milk jug, carafe]
    parts:
      body: {role: body, area: [0.45, 0.95], elongation: [1, 1.8], largest: true, width: wide,
             shapes: [circle, ellipse, rectangle], why: "the body that holds the liquid"}
      handle: {role: grip, area: [0.03, 0.35], elongation: [1, 6], width: narrow, position: end,
               attached_to: body, why: "the loop handle on its side"}
      spout: {role: function, area: [0.005, 0.15], elongation: [1, 5], width: narrow, position: end,
              required: false, attached_to: body, why: "the spout it pours from"}
    tasks:
      use: {handle: 10, body: 4, spout: 1}
      handover: {handle: 9, body: 6, spout: 2}
      pickup: {handle: 9, body: 7, spout: 2}
      clean: {handle: 9, body: 4, spout: 2}

  frying pan:
    aliases: [skillet, fry pan, frypan, omelette pan]
    parts:
      body: {role: body, area: [0.45, 0.92], elongation: [1, 1.6], shapes: [circle, ellipse], largest: true,
             heats: true, why: "the round pan that goes on the heat"}
      handle: {role: grip, area: [0.06, 0.45], elongation: [2.5, 15], position: end, attached_to: body,
               why: "the long handle"}
    tasks:
      use: {handle: 10, body: 2}
      handover: {handle: 9, body: 3}
      pickup: {handle: 10, body: 4}
      clean: {handle: 9, body: 4}

  stock pot:
    aliases: [stockpot, soup pot, stew pot, big pot, casserole]
    parts:
      lid: {role: cover, area: [0.45, 0.95], elongation: [1, 1.6], shapes: [circle, ellipse], largest: true,
            heats: true, why: "the lid, all one sees of the pot from above"}
      knob: {role: cover, area: [0.003, 0.08], elongation: [1, 2.5], position: middle, required: false,
             why: "the knob on the lid"}
      handle: {role: grip, area: [0.01, 0.2], elongation: [1, 6], width: narrow, position: end, several: true,
               attached_to: lid, why: "one of the two side handles"}
    tasks:
      use: {handle: 10, lid: 2, knob: 3}
      handover: {handle: 9, lid: 2, knob: 2}
      pickup: {handle: 10, lid: 2, knob: 2}
      clean: {handle: 9, lid: 3, knob: 3}

  jar:
    aliases: [jam jar, honey jar, mason jar, jar of jam, jar of honey, pickle jar]
    parts:
      lid: {role: cover, area: [0.4, 0.95], elongation: [1, 1.4], shapes: [circle, ellipse], largest: true,
            why: "the lid on top, most of what one sees from above"}
      body: {role: body, area: [0.05, 0.6], elongation: [1, 3], required: false,
             why: "the glass body around and below the lid"}
    tasks:
      use: {body: 9, lid: 3}
      handover: {body: 8, lid: 6}
      pickup: {body: 8, lid: 7}
      clean: {body: 8, lid: 4}

  spray bottle:
    aliases: [sprayer, spray, mister, plant mister, cleaning spray, trigger sprayer]
    parts:
      body: {role: body, area: [0.4, 0.9], elongation: [1, 3], largest: true, width: wide,
             why: "the bottle that holds the liquid"}
      neck: {role: grip, area: [0.03, 0.3], elongation: [1, 5], width: narrow, attached_to: body,
             why: "the narrow neck under the trigger, where the hand holds it"}
      trigger: {role: grip, area: [0.005, 0.1], elongation: [1, 5], width: narrow, required: false,
                why: "the trigger pulled by the fingers"}
      head: {role: function, area: [0.02, 0.25], elongation: [1, 3], position: end, required: false,
             why: "the spray head with the nozzle"}
    tasks:
      use: {neck: 10, trigger: 9, body: 5, head: 3}
      handover: {neck: 9, trigger: 8, body: 7, head: 3}
      pickup: {neck: 8, trigger: 6, body: 9, head: 3}
      clean: {neck: 8, body: 8, trigger: 5, head: 2}

  marker:
    aliases: [felt pen, felt tip, felt tip pen, pen, whiteboard marker, sharpie, highlighter]
    parts:
      body: {role: grip, area: [0.5, 0.95], elongation: [3, 25], largest: true, why: "the barrel one writes with"}
      cap: {role: cover, area: [0.05, 0.45], elongation: [1, 5], position: end, required: false,
            why: "the cap on the writing end"}
    tasks:
      use: {body: 10, cap: 1}
      handover: {body: 9, cap: 4}
      pickup: {body: 9, cap: 5}
      clean: {body: 9, cap: 4}

  hanger:
    aliases: [coat hanger, clothes hanger, hanger for a shirt]
    parts:
      shoulder: {role: body, area: [0.2, 0.8], elongation: [2, 20], several: true, largest: true,
                 why: "the sloping shoulders that hold the garment"}
      bar: {role: body, area: [0.05, 0.45], elongation: [4, 40], required: false, why: "the bottom bar"}
      hook: {role: grip, area: [0.02, 0.3], elongation: [1, 4], position: end, attached_to: shoulder,
             why: "the hook it hangs from"}
    task_phrases:
      hang: [hang, hang up, hook the hanger, on the rail, on the clothes rail, over the wardrobe bar]
    tasks:
      hang: {shoulder: 9, bar: 8, hook: 0}
      use: {shoulder: 9, bar: 8, hook: 1}
      handover: {hook: 9, shoulder: 8, bar: 6}
      pickup: {hook: 9, shoulder: 8, bar: 7}
      clean: {shoulder: 8, bar: 8, hook: 6}

  flashlight:
    aliases: [torch, electric torch, pocket torch, flash light]
    parts:
      body: {role: grip, area: [0.4, 0.9], elongation: [2, 10], largest: true, why: "the barrel held in the hand"}
      head: {role: function, area: [0.1, 0.5], elongation: [1, 2.5], position: end, width: wide,
             attached_to: body, why: "the wide lamp end"}
      cap: {role: cover, area: [0.02, 0.2], elongation: [1, 3], position: end, required: false,
            why: "the tail cap over the batteries"}
    tasks:
      use: {body: 10, head: 3, cap: 3}
      handover: {body: 9, head: 5, cap: 3}
      pickup: {body: 9, head: 6, cap: 4}
      clean: {body: 9, head: 4, cap: 3}

# ---- language: what the offline reasoner reads from a task's wording (intent.py) ----
# part_terms: canonical part name -> phrases that name it (whatever the object). A phrase may
#   describe the part rather than name it ("the heavy end" -> head). Matched longest first.
part_terms:
  handle: [handles, grip, grips, handgrip, hand grip, haft, hilt, long grip, pistol grip, loop handle]
  body: [cup part, middle, bottle itself, main part, barrel, cup itself, bottle part, container, vessel,
         the pot itself, jar itself, casing, case, housing]
  head: [heavy end, metal head, striking end, wide front end, front end, lamp end, hammerhead, working end,
         spray head, sprayer head, nozzle head, brush head]
  shaft: [metal shaft, thin steel rod, steel rod, rod, metal part, shank, stem of the screwdriver]
  blade: [blades, cutting edge, sharp end, sharp edge]
  jaw: [jaws, cutting jaws, nose, mouth, cutting end]
  neck: [bottleneck, bottle neck, narrow top part, narrow top, narrow part]
  cork: [stopper]
  glass: [glass end, round end, bulb part, glass part, globe]
  base: [screw base, metal base, threaded end, metal end]
  lid: [cover, covering]
  knob: [lid knob, knob on the lid, little handle on top]
  cap: [tail cap, end cap, back end, bottom cap, screw top, top cap]
  rim: [lip, edge of the cup, brim, lip at the top]
  hook: [curved bit at the top, curved bit, hanging loop, loop at the top]
  shoulder: [shoulders, arms of the hanger]
  bar: [crossbar, bottom bar]
  trigger: [spray trigger, lever]
  spout: [nozzle, pouring lip]
  switch: [button, on switch, power switch]
  stem: [stalk]
  petal: [petals, blossom, bloom, flower head]
  lens: [lenses, glasses part]
  arm: [arms, temple, temples, earpiece, ear piece]

language:
  # the task reader's verb classes (shapegrasp/reasoning/task_reading): a few seed verbs per intent,
  # before the task_types phrases; any other verb is placed through WordNet (a shared sense, or a
  # sense within two hypernym steps of a seed's), else it is unknown
  intent_verbs:
    handover: [hand, hand over, give, pass, offer, deliver, present, bring, toss, slide, lend, hold out]
    steady: [steady, stabilize, stabilise, brace]
    open: [open, uncover, uncap, uncork]
    place: [put, put away, put back, put down, place, lay, set down, store, stow, tidy, tidy away, shelve, hang up]
    use: [use, utilize, employ, wield, operate]
    pickup: [pick up, lift, raise, hold, grab, grasp, carry, take, move, fetch, get, hoist, collect, grip]
    clean: [clean, wash, wipe, rinse, scrub, dry]
  sharp_words: [sharp, razor sharp, pointy, pointed, serrated, jagged]
  fragile_words: [fragile, delicate, breakable, brittle]
  hot: [hot, steaming, boiling, piping, scorching, simmering, scalding, burning, just off the stove,
        off the stove, came off the stove, off the heat, off the burner, fresh from the machine,
        mind the heat, careful it is hot, just been poured, just boiled, freshly brewed, warm]
  handover: [hand, give, pass, offer, deliver, bring me, let me have, may i borrow, can i have, could i have]
  receiver_uses: [pour, spray, screw, fit, switch, turn it on, use it, start, write, cut, drink, light,
                  put it in, plug, hammer, stir]
  open: [take the lid off, take off the lid, lift the lid, lift the cover off, take the cover off, uncover,
         open, unscrew the lid, unscrew the cap, twist the lid off, twist off the lid, uncap, take the cap off,
         pull the lid off, pull the cap off, remove the lid, remove the cap, take off the cap, unscrew the tail cap,
         pop the lid, peek, raise the lid]
  covers: [lid, cap, cork, knob]
  cover_words: [lid, cap, cover, cork, top, stopper]
  drinks: [coffee, tea, cocoa, hot chocolate, latte, cappuccino, espresso, drink, milk, soup, broth]
  handover_patterns:   # regular expressions over the normalised task: a hand-over to a person
    - "\\b(?:hand|pass|give|bring|offer|deliver|toss|slide)\\b(?: \\w+){0,5}? (?:me|him|her|them|us|over|across)\\b"
    - "\\b(?:can|could|may) (?:i|we) (?:have|borrow|get)\\b"
    - "\\bi(?:'d| would)? (?:love|like) (?:my|the|a|that|some)\\b"
    - "\\bi (?:need|could use|want) (?:the|that|this|those|a|an|my|your)\\b"
    - "\\blet (?:me|him|her|them) have\\b"

# ---- objects the knowledge does not know: the parts any object may have (part_assignment.py
#   matches them against the graph like a category's parts). ``default``: those expected of
#   every unknown object; a part the task names is added. part_of: a part that is not a node of
#   its own (a rim belongs to the body).
generic_parts:
  default: [body, handle, top piece]
  parts:
    body: {role: body, area: [0.25, 1.0], elongation: [1, 4], largest: true, width: wide, heats: true,
           required: false, why: "the main body, the largest part"}
    handle: {role: grip, area: [0.04, 0.6], elongation: [1.3, 30], width: narrow, required: false,
             attached_to: body, why: "a narrow part made to be held, fixed to the body"}
    end piece: {role: other, area: [0.003, 0.1], elongation: [1, 5], position: end, required: false,
                why: "a small piece at one end"}
    top piece: {role: cover, area: [0.003, 0.12], elongation: [1, 2.5], position: middle, width: narrow,
                required: false, why: "a small piece in the middle, on top"}
    head: {role: function, area: [0.05, 0.6], elongation: [1, 4], position: end, required: false,
           why: "the working end"}
    lid: {role: cover, area: [0.2, 0.95], elongation: [1, 1.7], shapes: [circle, ellipse], required: false,
          why: "the lid on top"}
    knob: {role: cover, area: [0.003, 0.1], elongation: [1, 2.5], position: middle, width: narrow,
           required: false, why: "a small knob, on the lid"}
    lid knob: {role: cover, part_of: lid, required: false, why: "a knob that is not a part of its own"}
    cap: {role: cover, area: [0.01, 0.35], elongation: [1, 6], position: end, width: narrow, required: false,
          why: "a cap at one end"}
    spout: {role: function, area: [0.01, 0.2], elongation: [1.5, 8], position: end, width: narrow,
            required: false, why: "the spout it pours from"}
    shaft: {role: function, area: [0.03, 0.5], elongation: [4, 60], width: narrow, position: end,
            required: false, why: "a thin shaft"}
    neck: {role: grip, area: [0.05, 0.35], elongation: [1.5, 10], width: narrow, position: end,
           required: false, why: "a narrow neck"}
    blade: {role: function, area: [0.1, 0.8], elongation: [2, 15], position: end, hazards: [sharp],
            required: false, why: "a sharp blade"}
    jaw: {role: function, area: [0.05, 0.5], elongation: [1, 4], position: end, hazards: [sharp],
          required: false, why: "the jaws"}
    trigger: {role: grip, area: [0.005, 0.15], elongation: [1, 4], width: narrow, required: false,
              why: "a trigger pressed by a finger"}
    hook: {role: grip, area: [0.02, 0.3], position: end, required: false, why: "a hook"}
    rim: {role: body, part_of: body, required: false, why: "the rim of the body"}
