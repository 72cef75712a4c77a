# Scenarios: what the table in front of the robot holds, and how the robot describes where it is.
# Each scene lists catalogue labels; `choose` (optional) draws that many of them per seed, so
# seeds differ in which objects are out as well as where. Objects are placed at random without
# overlap inside the robot's workspace (robot.yaml). An entry may fix a pose instead:
#   - {label: mug, xy_m: [0.45, 0.10], yaw_rad: 0.0}
scenes:
  kitchen:
    description: a kitchen
    choose: 6
    objects: [apple, banana, orange, water bottle, mug, kitchen knife, spoon, fork, milk carton, salt shaker, sponge, bowl]
  tea table:
    # two mugs alike but for their colour: "a mug, please" must be answered with "which one?"
    description: a kitchen
    objects: [red mug, blue mug, apple, spoon, water bottle]
  office:
    description: an office
    choose: 6
    objects: [pen, marker, stapler, notebook, scissors, phone, mug, sticky notes, calculator, water bottle]
  bathroom:
    description: a bathroom
    choose: 6
    objects: [toothbrush, toothpaste, soap bar, shampoo bottle, sponge, comb, hairbrush, hand sanitizer]
  workshop:
    description: a workshop
    choose: 6
    objects: [hammer, screwdriver, wrench, pliers, tape measure, utility knife, glue stick, marker, flashlight]
  nursery:
    description: a nursery
    choose: 6
    objects: [baby bottle, pacifier, teddy bear, rubber duck, toy car, rattle, toy block, thermometer]
  living room:
    description: a living room
    choose: 6
    objects: [tv remote, phone, book, glasses case, candle, wallet, keys, soda can, tissue box, lighter]
  dining room:
    description: a dining room
    choose: 6
    objects: [fork, spoon, kitchen knife, cup, glass, salt shaker, pepper shaker, plate, water bottle]
  bedroom:
    description: a bedroom
    choose: 6
    objects: [book, glasses case, phone, alarm clock, hairbrush, water bottle, candle, wallet, keys]
  garage:
    description: a garage
    choose: 6
    objects: [wrench, hammer, screwdriver, pliers, flashlight, spray bottle, oil can, duct tape, tape measure]
  sickroom:
    description: a sickroom
    choose: 6
    objects: [pill bottle, thermometer, water bottle, tissue box, glass, bandage roll, cough syrup, orange, phone]
  study:
    description: a study
    choose: 6
    objects: [book, notebook, pen, eraser, calculator, glasses case, mug, marker, sticky notes]
  café:
    description: a café
    choose: 6
    objects: [cup, mug, spoon, croissant, muffin, water bottle, glass, lemon, phone]
  playroom:
    description: a playroom
    choose: 6
    objects: [teddy bear, toy car, rubber duck, tennis ball, toy block, rattle, book]
  laundry room:
    description: a laundry room
    choose: 5
    objects: [spray bottle, sponge, soap bar, hand sanitizer, scissors, wallet, keys]
  classroom:
    description: a classroom
    choose: 6
    objects: [pen, marker, eraser, glue stick, scissors, notebook, calculator, apple, juice box]
  picnic:
    description: a picnic table in a park
    choose: 6
    objects: [apple, banana, juice box, soda can, water bottle, tennis ball, fork, lighter, cup]
