# Places the robot works in. `description` goes after "You are in"; `objects` is the pool of
# labels the generator draws a table's contents from (each must be a label in objects/).
- name: kitchen
  description: a kitchen
  objects: [apple, banana, orange, lemon, pear, grapes, tomato, onion, garlic, potato, carrot, avocado, bread, baguette, butter, cheese, egg carton,
    milk carton, orange juice, water bottle, cereal box, oatmeal, flour bag, sugar bag, rice bag, pasta, olive oil, vinegar, salt shaker, pepper shaker,
    honey jar, jam jar, peanut butter, nutella, spice jar, soy sauce, ketchup bottle, tea bags, coffee beans, canned soup, canned beans, tuna can, instant noodles,
    kitchen knife, bread knife, paring knife, cleaver, peeler, grater, cutting board, frying pan, saucepan, wok, baking tray, muffin tin, mixing bowl, whisk,
    spatula, wooden spoon, ladle, tongs, rolling pin, measuring cup, measuring spoons, kitchen scale, colander, sieve, can opener, bottle opener, corkscrew,
    garlic press, pizza cutter, ice cream scoop, oven mitt, tea towel, paper towel, aluminium foil, plastic wrap, food container, zip bag, kettle, teapot,
    french press, coffee grinder, jug, water filter jug, lemon squeezer, egg timer, skewers, mortar and pestle, funnel, pastry brush, lighter, matches,
    mug, cup, glass, plate, bowl, fork, spoon, butter knife, sponge, dish soap, dishwasher tablets, all-purpose cleaner, rubber gloves, bleach, oven cleaner,
    drain cleaner, trash bags, recipe book, phone, radio, lunch box, fire blanket, fire extinguisher, mouse trap, fly swatter, toaster, microwave, fridge, oven,
    blender, hand mixer, stand mixer, air fryer, rice cooker, slow cooker, food processor, coffee machine, dishwasher, sink, trash can, salad spinner,
    casserole dish, stock pot, dish rack, herb pot, bottle brush, pet food, pet bowl, ice cream, yogurt, mushrooms, broccoli, lettuce, cucumber, bell pepper, lime, mango, peach, pizza box, smoke alarm,
    baking powder, bbq sauce, biscuit tin, blueberries, bread bin, cake tin, cherries, cocoa powder, cookie cutter, cream cheese, dish brush, hummus, ice cube tray, juicer, kitchen cabinet, kitchen shears, kitchen thermometer, kiwi, knife block, maple syrup, milk frother, olives, pickles, pineapple, plum, potato masher, ramekin, raisins, rice cakes, salad dressing, sandwich toaster, saucer, sausages, scouring pad, slotted spoon, soup spoon, spice rack, sugar cubes, sweetener, tea infuser, teaspoon, tofu, tortilla wraps, waffle maker, washing up bowl, ham, napkin holder, toothpicks,
    coconut, pumpkin, celery, spinach, cabbage, cauliflower, zucchini, eggplant, frozen peas, ginger, chili pepper, raw chicken, steak, bacon, salmon, prawns, jar, compost caddy, recycling bin, plastic bag, paper bag]
- name: dining room
  description: a dining room
  objects: [plate, bowl, fork, spoon, butter knife, steak knife, glass, wine glass, mug, cup, napkin, placemat, coaster, serving tray, salad bowl, gravy boat,
    butter dish, salt shaker, pepper shaker, pitcher, jug, wine bottle, champagne bottle, water bottle, sparkling water, bread, baguette, cheese, cake, cake stand,
    candle, candle holder, vase, flowers, tablecloth, corkscrew, chopsticks, egg cup, teapot, sugar bowl, milk bottle, ketchup bottle, mustard bottle,
    hot sauce, olive oil, table, chair, high chair, sippy cup, bib, grapes, apple, orange, tv remote, phone, greeting card, gift bag, fairy lights,
    napkin holder, toothpicks, saucer, teaspoon, soup spoon, ice bucket, olives, ramekin, sugar cubes]
- name: living room
  description: a living room
  objects: [tv remote, air conditioner remote, game controller, phone, tablet, laptop, book, magazine, newspaper, tissue box, blanket, cushion, pillow,
    candle, lighter, matches, coaster, mug, cup, glass, water bottle, soda can, beer can, wine glass, chips, popcorn, chocolate bar, nuts, orange, apple,
    banana, reading glasses, glasses case, wallet, keys, headphones, bluetooth speaker, smart speaker, board game, playing cards, dice, chess set, puzzle,
    picture frame, family photo, photo album, vase, flowers, potted plant, cactus, reed diffuser, incense sticks, fairy lights, snow globe, figurine,
    teddy bear, toy car, lego, doll, electric fan, portable heater, lamp, sofa, armchair, coffee table, tv, games console, bookshelf, rug, curtains,
    fireplace, radiator, digital photo frame, phone charger, power bank, handheld console, vr headset, feather duster, microfiber cloth, cat toy, dog toy,
    knitting needles, yarn, crochet hook, ukulele, guitar, slippers, sweater, umbrella, globe, air freshener, ashtray, cigarettes, hot water bottle, camcorder, drone, fish food, christmas ornament, smoke alarm, whiskey bottle,
    bean bag, ottoman, tv stand, dvd, streaming stick, record player, vinyl record, fish tank, bird cage, hamster cage, dog bed, scratching post, catnip, ceiling fan, air conditioner, robot vacuum, security camera, smart plug, laser pointer, nerf gun, remote control car, marbles, slinky, bouncy ball, darts, dartboard, e-cigarette, chewing gum, mints, gummy bears, cold and flu sachets, vapour rub, wireless charger, stylus, bookmark, phone case]
- name: bedroom
  description: a bedroom
  objects: [alarm clock, phone, phone charger, book, e-reader, reading glasses, glasses case, water bottle, glass, tissue box, lamp, night light, pillow,
    blanket, duvet, bed sheets, electric blanket, hot water bottle, pajamas, slippers, bathrobe, socks, sweater, jacket, t-shirt, belt, tie, scarf,
    beanie, cap, shoes, sunglasses, wallet, keys, handbag, backpack, suitcase, wristwatch, watch box, necklace, earrings, ring, hairbrush, comb, hair tie,
    hair clip, hair band, hair dryer, hair straightener, perfume, deodorant, lotion, face cream, lip balm, makeup bag, lipstick, mascara, makeup remover,
    compact mirror, hand mirror, nail file, nail polish, cotton pads, ear plugs, sleep mask, candle, reed diffuser, teddy bear, stuffed animal,
    picture frame, family photo, clothes hanger, lint roller, laptop, headphones, earbuds, tablet, planner, notebook, pen, bed, wardrobe,
    chest of drawers, nightstand, mirror, rug, curtains, humidifier, electric fan, portable heater, fairy lights, lava lamp, sanitary pads,
    contact lens case, contact lens solution, painkillers, eye drops, air purifier, digital watch,
    dress, jeans, shorts, leggings, underwear, swimsuit, raincoat, winter coat, bracelet, keychain, dressing table, foundation, eyeliner, eyeshadow palette, makeup brush, hair spray, dry shampoo, garment steamer, condoms, sleeping pills, ceiling fan, air conditioner, wireless charger, bookmark, phone case, compression socks, wrist brace, cold sore cream, menstrual cup, smart plug]
- name: bathroom
  description: a bathroom
  objects: [toothbrush, electric toothbrush, toothpaste, dental floss, mouthwash, cup, plastic cup, soap bar, hand soap, shampoo bottle, conditioner,
    shower gel, bath towel, hand towel, washcloth, loofah, hairbrush, comb, hair dryer, hair tie, hair clip, hair gel, razor, electric shaver, shaving cream,
    deodorant, perfume, lotion, face cream, lip balm, sunscreen, cotton pads, cotton buds, makeup remover, tweezers, nail clippers, nail file,
    nail polish remover, toilet paper, tissue box, wet wipes, hand sanitizer, shower cap, bath salts, sanitary pads, contact lens case,
    contact lens solution, bathroom scale, rubber duck, baby shampoo, bathrobe, toilet cleaner, toilet brush, plunger, bleach, glass cleaner,
    spray bottle, air freshener, scrub brush, sponge, rubber gloves, drain cleaner, pill bottle, painkillers, bandage box, eye drops, nasal spray,
    mirror, sink, toilet, bathtub, trash can, laundry basket, candle, reed diffuser, face mask,
    bath mat, face wash, hair spray, dry shampoo, pumice stone, nail brush, tongue scraper, menstrual cup, condoms, hair clippers, ear drops, cold sore cream, foundation, makeup brush]
- name: office
  description: an office
  objects: [pen, pencil, mechanical pencil, marker, highlighter, whiteboard marker, eraser, correction tape, notebook, sticky notes, notepad, printer paper,
    envelope, stapler, staple remover, paper clips, binder clip, scissors, tape dispenser, glue stick, ruler, calculator, hole punch, ring binder,
    file folder, clipboard, desk organiser, rubber bands, push pins, label maker, stamp, business cards, calendar, planner, laptop, computer mouse,
    keyboard, webcam, headphones, phone, cordless phone, phone charger, usb cable, hdmi cable, usb stick, external hard drive, ink cartridge,
    presentation clicker, mug, coffee cup, water bottle, reusable water bottle, travel mug, granola bar, apple, banana, hand sanitizer, tissue box,
    potted plant, cactus, lamp, electric fan, stress ball, reading glasses, id card, lunch bag, monitor, desktop computer, printer, photocopier,
    paper shredder, whiteboard, filing cabinet, desk, office chair, water dispenser, vending machine, projector, wall clock, trash can, bento box, walkie talkie,
    mouse pad, laptop stand, letter tray, laminator, index cards, postage stamps, ink pad, cheque book, stylus, wireless charger, memory card, travel adapter, chewing gum, mints, laser pointer, security camera]
- name: home office
  description: a home office
  objects: [laptop, computer mouse, keyboard, webcam, microphone, headphones, earbuds, monitor, phone, phone charger, power bank, usb cable, usb stick,
    external hard drive, printer, ink cartridge, router, notebook, sticky notes, pen, pencil, highlighter, stapler, scissors, tape dispenser, ruler,
    calculator, file folder, ring binder, planner, calendar, envelope, printer paper, paper clips, desk organiser, mug, coffee cup, water bottle,
    tea bags, cookies, granola bar, tissue box, lamp, potted plant, cactus, stress ball, fidget spinner, reading glasses, blanket, cushion, desk,
    office chair, bookshelf, dictionary, book, electric fan, portable heater, smart speaker, graphics tablet, paper shredder,
    mouse pad, laptop stand, letter tray, memory card, stylus, smart plug, cheque book, postage stamps, index cards, ceiling fan]
- name: study
  description: a study
  objects: [book, dictionary, atlas, map, globe, notebook, pen, fountain pen, pencil, eraser, pencil sharpener, ruler, highlighter, sticky notes,
    magnifying glass, reading glasses, glasses case, lamp, laptop, calculator, file folder, envelope, stamp, letter opener, hourglass,
    textbook, planner, calendar, pencil case, desk, office chair, bookshelf, mug, tea bags, water bottle, phone, headphones, usb stick,
    printer, paper clips, stapler, scissors, ink cartridge, smart speaker,
    bookmark, index cards, protractor, postage stamps, cheque book, ink pad]
- name: workshop
  description: a workshop
  objects: [screwdriver, screwdriver set, hammer, rubber mallet, wrench, allen key, pliers, wire cutters, tape measure, spirit level, utility knife,
    handsaw, hacksaw, power drill, drill bits, nails, screws, wall plugs, duct tape, electrical tape, masking tape, super glue, wood glue, sandpaper,
    paint brush, paint roller, paint can, putty knife, chisel, clamp, vice grips, socket set, flashlight, head torch, stud finder, voltage tester,
    soldering iron, glue gun, hot glue sticks, zip ties, work gloves, safety goggles, ear defenders, toolbox, crowbar, step ladder, extension cord,
    light bulb, batteries, wd-40, padlock, pencil, marker, rope, bungee cords, bucket, broom, dustpan and brush, radio, water bottle, mug,
    staple gun, caulk gun, silicone sealant, wood filler, paint tray, dust mask, knee pads, bolt cutters, pipe wrench, multimeter, tool belt, angle grinder, workbench, fuse]
- name: garage
  description: a garage
  objects: [car jack, jumper cables, ice scraper, jerry can, wd-40, socket set, wrench, screwdriver, hammer, pliers, toolbox, flashlight, head torch,
    work gloves, duct tape, bungee cords, rope, bike pump, bike lock, bicycle helmet, skateboard, football, basketball, tennis racket, garden hose,
    bucket, sponge, microfiber cloth, extension cord, step ladder, storage box, cardboard box, trash bags, lawn mower, leaf blower, wheelbarrow,
    shovel, rake, paint can, batteries, padlock, rat poison, mouse trap, fire extinguisher, cool box, camping chair, tent, sleeping bag, hi-vis vest,
    rain boots, umbrella, keys,
    bolt cutters, angle grinder, workbench, car charger, dust mask, tool belt, fuse, scooter, fishing rod, life jacket, tarp, dry bag, hammock, bug spray,
    bicycle, surfboard, skis, snowboard, recycling bin]
- name: garden shed
  description: a garden shed
  objects: [watering can, plant mister, trowel, hand fork, secateurs, shovel, rake, garden hose, flower pot, seed packet, seed tray, compost bag,
    plant food, weed killer, slug pellets, plant labels, garden twine, bamboo canes, gardening gloves, kneeling pad, lawn mower, hedge trimmer,
    wheelbarrow, bird feeder, bird seed, plant pot saucer, solar lights, garden shears, leaf blower, sunhat, rain boots, bucket, work gloves,
    padlock, rat poison, flashlight,
    sprinkler, hose nozzle, loppers, hoe, flower bulbs, hanging basket, bug spray, garden gnome]
- name: greenhouse
  description: a greenhouse
  objects: [watering can, plant mister, trowel, hand fork, secateurs, flower pot, potted plant, cactus, herb pot, seed packet, seed tray, compost bag,
    plant food, slug pellets, plant labels, garden twine, bamboo canes, gardening gloves, kneeling pad, plant pot saucer, tomato, cucumber,
    bell pepper, strawberries, sunhat, water bottle, spray bottle, insect repellent, notebook, pencil, thermometer, bucket, garden hose,
    sprinkler, hose nozzle, bug spray, flower bulbs, hanging basket, ph strips,
    pumpkin, chili pepper, zucchini, eggplant, spinach, cabbage, basket]
- name: garden
  description: a back garden
  objects: [watering can, garden hose, trowel, secateurs, flower pot, potted plant, flowers, bird feeder, bird seed, solar lights, sunhat, sunscreen,
    sunglasses, water bottle, iced tea, lemonade, beer bottle, frisbee, football, kite, bubble wand, water gun, toy bucket, tennis ball,
    badminton racket, shuttlecock, camping chair, cool box, barbecue, tongs, skewers, lighter, fire starter, insect repellent,
    fly swatter, picnic blanket, blanket, paper plate, plastic cup, plastic cutlery, napkin, watermelon, corn, marshmallows, dog toy,
    dog leash, lawn mower, rake, wheelbarrow, umbrella,
    sprinkler, hose nozzle, loppers, hoe, hanging basket, garden gnome, hammock, beach ball, hula hoop, bbq sauce, hot dog, burger, sausages, bench, swimsuit, swimming float, scooter, nerf gun, bouncy ball, volleyball, rugby ball, baseball glove,
    pumpkin, basket, bicycle, compost caddy]
- name: nursery
  description: a child's nursery
  objects: [baby bottle, pacifier, teething ring, bib, burp cloth, diaper, diaper cream, changing mat, baby wipes, baby spoon, baby blanket,
    baby carrier, baby shampoo, baby thermometer, breast pump, nursing pillow, baby rattle, baby monitor, night light, baby formula, baby food jar,
    sippy cup, teddy bear, stuffed animal, rubber duck, shape sorter, stacking cups, toy xylophone, picture book, building blocks, washcloth,
    hand towel, tissue box, wet wipes, hand sanitizer, nail clippers, syringe, medicine cup, thermometer, humidifier, crib, high chair, stroller,
    chest of drawers, rug, curtains, lamp, laundry basket, socks, blanket, cotton buds, cotton pads, bottle brush, water bottle, mug, phone,
    baby grow, baby socks, baby nail scissors, bottle warmer, bottle steriliser, changing bag, changing table, play mat, potty, teething gel, nasal aspirator, vapour rub, baby car seat]
- name: playroom
  description: a children's playroom
  objects: [teddy bear, stuffed animal, toy car, toy train, rubber duck, building blocks, lego, doll, action figure, puzzle, board game, playing cards,
    dice, rubik's cube, fidget spinner, yo-yo, kite, bubble wand, play dough, toy dinosaur, toy robot, water gun, toy xylophone, shape sorter,
    stacking cups, picture book, toy bucket, balloon, colouring book, crayons, coloured pencils, marker, glue stick, scissors,
    coloured paper, glitter, juice box, sippy cup, apple, banana, cookies, wet wipes, tissue box, storage box, handheld console, game controller,
    tambourine, maracas, tennis ball, frisbee, stress ball,
    bouncy ball, marbles, slinky, remote control car, puppet, toy tea set, toy drum, nerf gun, dress-up costume, magnetic tiles, hula hoop, stickers, chalk, bean bag, recorder, triangle, play mat, beach ball,
    piggy bank, basket]
- name: classroom
  description: a classroom
  objects: [pen, pencil, eraser, pencil sharpener, ruler, highlighter, marker, whiteboard marker, notebook, printer paper, scissors, glue stick,
    tape dispenser, stapler, calculator, pencil case, crayons, coloured pencils, coloured paper, dictionary, atlas, globe, book, picture book,
    colouring book, map, sticky notes, clipboard, file folder, laptop, tablet, projector, presentation clicker, backpack, lunch box, water bottle,
    juice box, apple, tissue box, hand sanitizer, whistle, stopwatch, magnifying glass, wall clock, whiteboard, desk, chair, trash can,
    chalk, protractor, index cards, stickers, recorder, triangle, laminator, bookmark, paint pens]
- name: sickroom
  description: a sickroom at home
  objects: [pill bottle, pill organizer, painkillers, cough syrup, throat lozenges, allergy tablets, antacid, vitamins, thermometer,
    blood pressure monitor, pulse oximeter, glucose meter, inhaler, bandage box, first aid kit, antiseptic cream, heat pack, ice pack,
    hot water bottle, eye drops, nasal spray, medicine cup, syringe, tissue box, pocket tissues, wet wipes, hand sanitizer, face mask,
    water bottle, glass, cup, straw, mug, tea bags, honey jar, lemon, orange juice, crackers, canned soup, bowl, spoon, blanket, pillow, cushion,
    book, magazine, tv remote, phone, reading glasses, walking cane, bedpan, humidifier, washcloth, bath towel, service bell,
    cold and flu sachets, vapour rub, rehydration sachets, ear drops, nebulizer, sleeping pills, compression socks, walking frame, knee brace, wrist brace, cold sore cream, blister plasters, insulin pen, sharps bin,
    frozen peas, ginger]
- name: hospital ward
  description: a hospital ward
  objects: [pill bottle, pill organizer, painkillers, thermometer, blood pressure monitor, pulse oximeter, glucose meter, stethoscope, inhaler,
    bandage box, gauze roll, elastic bandage, first aid kit, antiseptic wipes, antiseptic cream, hydrocortisone cream, ice pack, eye drops, syringe,
    medicine cup, disposable gloves, face mask, face shield, hand sanitizer, tissue box, water bottle, plastic cup, straw, jug, juice box,
    yogurt, sandwich, crackers, flowers, greeting card, book, magazine, tablet, phone, headphones, reading glasses, hearing aid, denture case,
    walking cane, crutches, wheelchair, sling, bedpan, hospital bed, clipboard, pen, blanket, pillow, slippers, bathrobe, wet wipes,
    walking frame, nebulizer, insulin pen, sharps bin, compression socks, knee brace, wrist brace, rehydration sachets, sleeping pills, nicotine patches]
- name: pharmacy counter
  description: a pharmacy, behind the counter
  objects: [pill bottle, painkillers, cough syrup, throat lozenges, allergy tablets, antacid, vitamins, thermometer, baby thermometer,
    blood pressure monitor, pulse oximeter, glucose meter, inhaler, epipen, bandage box, gauze roll, elastic bandage, first aid kit,
    antiseptic cream, antiseptic wipes, hydrocortisone cream, heat pack, ice pack, hot water bottle, eye drops, nasal spray, insect repellent,
    after sun lotion, sunscreen, lip balm, hand sanitizer, face mask, pregnancy test, covid test, contact lens solution, toothpaste, toothbrush,
    dental floss, mouthwash, cotton buds, cotton pads, diaper cream, baby formula, sanitary pads, reading glasses, medicine cup, syringe,
    pill organizer, flea treatment, pocket tissues, tissue box, lotion, calculator, pen, bank card,
    blister plasters, rehydration sachets, vapour rub, cold and flu sachets, knee brace, wrist brace, compression socks, insulin pen, sharps bin, ear drops, nicotine patches, cold sore cream, teething gel, nasal aspirator, condoms, menstrual cup, sleeping pills, sweetener]
- name: utility room
  description: a utility room
  objects: [laundry detergent, laundry pods, fabric softener, stain remover, bleach, all-purpose cleaner, glass cleaner, spray bottle, sponge,
    scrub brush, microfiber cloth, rubber gloves, bucket, mop, broom, dustpan and brush, vacuum cleaner, handheld vacuum, feather duster,
    lint roller, clothes pegs, clothes hanger, iron, ironing board, drying rack, laundry basket, sewing kit, safety pin, shoe polish, ammonia,
    drain cleaner, toilet cleaner, trash bags, light bulb, batteries, flashlight, extension cord, step ladder, toolbox,
    washing machine, tumble dryer, dehumidifier, sink, cat litter, pet food, poop bags, socks, t-shirt, bath towel, fire extinguisher, pet brush, pet carrier, sewing machine, bubble wrap,
    garment steamer, robot vacuum, dish brush, scouring pad, litter tray, dog collar, fuse, shoelaces,
    recycling bin, compost caddy, plastic bag, basket]
- name: laundry room
  description: a laundry room
  objects: [laundry detergent, laundry pods, fabric softener, stain remover, bleach, laundry basket, clothes pegs, clothes hanger, iron,
    ironing board, drying rack, lint roller, sewing kit, safety pin, socks, t-shirt, sweater, jacket, pajamas, bath towel, hand towel, bed sheets,
    tea towel, spray bottle, rubber gloves, scissors, washing machine, tumble dryer, sink, bucket, coin purse, water bottle, phone, book,
    dehumidifier, trash can,
    garment steamer, jeans, underwear, leggings, shorts, dress, swimsuit, baby grow, shoelaces]
- name: pantry
  description: a pantry
  objects: [cereal box, oatmeal, rice bag, pasta, flour bag, sugar bag, salt shaker, pepper shaker, olive oil, vinegar, honey jar, jam jar,
    peanut butter, nutella, spice jar, soy sauce, hot sauce, ketchup bottle, mustard bottle, mayonnaise jar, canned soup, canned beans, tuna can,
    instant noodles, crackers, cookies, chips, popcorn, pretzels, nuts, chocolate bar, candy, granola bar, tea bags, coffee beans, potato, onion,
    garlic, bread, water bottle, soda bottle, juice box, apple juice, pet food, baby food jar, baby formula, trail mix, marshmallows, zip bag,
    food container, aluminium foil, plastic wrap, paper towel, trash bags, mouse trap, flashlight, step ladder,
    baking powder, cocoa powder, maple syrup, sugar cubes, sweetener, biscuit tin, raisins, rice cakes, tortilla wraps, olives, pickles, bbq sauce, salad dressing, gummy bears, chewing gum, mints,
    jar, paper bag, basket, coconut, ginger, plastic bag]
- name: bakery
  description: a bakery
  objects: [bread, baguette, bagel, croissant, muffin, donut, cake, cookies, flour bag, sugar bag, butter, egg carton, milk carton, honey jar,
    jam jar, nutella, rolling pin, mixing bowl, whisk, spatula, wooden spoon, measuring cup, measuring spoons, kitchen scale, sieve, baking tray,
    muffin tin, pastry brush, bread knife, oven mitt, tea towel, apron, cake stand, paper towel, plastic wrap, egg timer, ice cream scoop,
    stand mixer, hand mixer, oven, coffee cup, mug, napkin, paper plate, tongs, gift bag, menu,
    cake tin, cookie cutter, baking powder, cocoa powder, cream cheese, maple syrup, raisins, blueberries, cherries, ramekin, kitchen thermometer,
    paper bag, jar, pumpkin]
- name: café
  description: a café
  objects: [coffee cup, mug, cup, travel mug, glass, teapot, tea bags, coffee beans, french press, coffee grinder, milk bottle, milk carton, sugar bowl,
    spoon, fork, butter knife, plate, bowl, napkin, straw, coaster, menu, croissant, muffin, donut, cake, cookies, sandwich, bagel, baguette, smoothie,
    orange juice, sparkling water, iced tea, kombucha, water bottle, honey jar, salt shaker, pepper shaker, ketchup bottle, laptop, phone,
    newspaper, magazine, book, wallet, bank card, coin purse, keys, sunglasses, umbrella, tissue box, hand sanitizer, coffee machine, blender,
    table, chair, trash can, cake stand, serving tray, tongs, paper towel,
    milk frother, tea infuser, saucer, teaspoon, sugar cubes, sweetener, napkin holder, takeaway salad, sushi, pizza slice, hot dog, burger, cream cheese, maple syrup,
    paper bag, jar]
- name: lab
  description: a laboratory
  objects: [beaker, conical flask, test tube, test tube rack, pipette, graduated cylinder, petri dish, microscope, microscope slide, bunsen burner,
    safety glasses, lab gloves, wash bottle, reagent bottle, lab thermometer, digital scale, magnifying glass, lab notebook, stirring rod,
    filter funnel, filter paper, forceps, sample vial, hot plate stirrer, lab coat, disposable gloves, face shield, marker, pen, calculator, laptop,
    stopwatch, paper towel, spray bottle, first aid kit, fire extinguisher, fire blanket, matches, lighter, label maker, clipboard,
    water bottle, syringe,
    retort stand, burette, volumetric flask, ph strips, lab spatula, crucible tongs, evaporating dish, centrifuge, dropper bottle, sharps bin, multimeter, index cards]
- name: art studio
  description: an art studio
  objects: [paintbrush set, watercolour set, acrylic paint, canvas, easel, palette, palette knife, charcoal sticks, oil pastels, modelling clay,
    craft knife, cutting mat, glitter, coloured paper, sketchbook, pencil, eraser, pencil sharpener, coloured pencils, crayons, marker, ruler,
    masking tape, glue stick, glue gun, hot glue sticks, scissors, fabric scissors, knitting needles, yarn, crochet hook, pin cushion, sewing kit,
    apron, paint brush, jug, bucket, paper towel, sponge, spray bottle, microfiber cloth, super glue, picture frame, lamp, mug, water bottle, camera, sewing machine, hourglass,
    paint pens, embroidery hoop, clay sculpting tools, dust mask, staple gun, stickers, ink pad, chalk]
- name: music room
  description: a music room
  objects: [guitar, ukulele, violin, violin bow, flute, harmonica, drumsticks, tambourine, maracas, electric keyboard, piano, metronome, guitar tuner,
    guitar pick, sheet music, music stand, rosin, headphones, microphone, bluetooth speaker, laptop, tablet, pencil, eraser, notebook, water bottle,
    throat lozenges, mug, toy xylophone, chair, stool, extension cord, usb cable, phone, microfiber cloth,
    recorder, trumpet, saxophone, clarinet, cello, bongo drums, triangle, capo, guitar strap, amplifier, record player, vinyl record, earbuds]
- name: gym
  description: a gym
  objects: [dumbbell, kettlebell, yoga mat, yoga block, resistance band, jump rope, foam roller, massage ball, stress ball, boxing gloves,
    swimming goggles, swim cap, sports water bottle, reusable water bottle, water bottle, sports drink, energy drink, protein shake, protein bar,
    granola bar, banana, coconut water, stopwatch, whistle, sweatband, gym towel, shin guards, climbing chalk, tennis ball, tennis racket,
    badminton racket, shuttlecock, table tennis bat, ping pong ball, football, basketball, headphones, earbuds, smartwatch, phone, padlock,
    deodorant, shower gel, bath towel, flip-flops, hand sanitizer, treadmill, exercise bike, ice pack, elastic bandage, bandage box, weight bench, digital watch,
    running shoes, gym bag, knee brace, wrist brace, compression socks, shorts, leggings, swimsuit, swimming float, snorkel, life jacket, rehydration sachets, blister plasters, football boots, baseball glove, volleyball, rugby ball]
- name: library
  description: a library
  objects: [book, picture book, dictionary, atlas, map, magazine, newspaper, recipe book, e-reader, notebook, pen, pencil, highlighter,
    sticky notes, eraser, reading glasses, glasses case, magnifying glass, laptop, tablet, headphones, phone, phone charger, usb stick,
    printer paper, stamp, id card, tote bag, backpack, water bottle, tissue box, hand sanitizer, lamp, desk, chair, bookshelf, photocopier,
    printer, wall clock, computer mouse, calculator, umbrella,
    bookmark, index cards, postage stamps, dvd, laptop stand, stylus, memory card]
- name: reception desk
  description: a lobby, behind the reception desk
  objects: [pen, notepad, sticky notes, clipboard, stapler, paper clips, envelope, stamp, business cards, calendar, planner, cordless phone, phone,
    laptop, computer mouse, keyboard, monitor, printer, id card, key card, keys, hand sanitizer, tissue box, water bottle, mug, candy, flowers, vase,
    potted plant, umbrella, umbrella stand, map, magazine, newspaper, calculator, label maker, tape dispenser, scissors, service bell, desk,
    office chair, water dispenser, coat rack, trash can, face mask, first aid kit,
    letter tray, postage stamps, ink pad, laminator, security camera, doorbell camera, chewing gum, mints, luggage tag, travel adapter]
- name: hotel room
  description: a hotel room
  objects: [key card, tv remote, air conditioner remote, phone, phone charger, kettle, mug, cup, glass, tea bags, coffee cup, sugar bowl, spoon,
    water bottle, sparkling water, soda can, beer can, chocolate bar, nuts, chips, cookies, menu, bath towel, hand towel, bathrobe, slippers,
    shampoo bottle, conditioner, shower gel, soap bar, toothbrush, toothpaste, hair dryer, shower cap, cotton buds, tissue box, toilet paper,
    suitcase, backpack, passport, wallet, sunglasses, umbrella, laptop, book, magazine, map, travel pillow, sleep mask, ear plugs, pillow,
    blanket, clothes hanger, iron, bed, mini fridge, tv, lamp, alarm clock, curtains, mirror, safe, desk, armchair,
    travel adapter, luggage tag, wireless charger, ceiling fan, air conditioner, garment steamer, swimsuit, dress, jeans, underwear, phone case, hair spray, face wash, condoms, streaming stick, sushi, pizza slice, burger]
- name: dorm room
  description: a student dorm room
  objects: [laptop, phone, phone charger, power bank, headphones, earbuds, bluetooth speaker, usb cable, usb stick, textbook, book, notebook,
    pen, highlighter, sticky notes, calculator, backpack, water bottle, reusable water bottle, mug, coffee cup, instant noodles, cereal box, chips,
    granola bar, energy drink, soda can, beer can, bowl, spoon, fork, kettle, hot plate, mini fridge, lamp, fairy lights,
    poster, bed, desk, pillow, blanket, laundry basket, laundry pods, bath towel, shower gel, flip-flops,
    hand sanitizer, tissue box, painkillers, playing cards, game controller, guitar, ukulele, umbrella, keys, wallet, id card, bank card,
    hair dryer, deodorant, trash can,
    bean bag, stylus, memory card, wireless charger, travel adapter, ice cube tray, condoms, e-cigarette, jeans, shorts, underwear, leggings, dartboard, darts, rice cakes, hummus, tortilla wraps, pizza slice, smart plug, phone case, hair clippers,
    plastic bag, jar, frozen peas]
- name: camping tent
  description: a camping tent
  objects: [sleeping bag, camping mat, lantern, head torch, flashlight, batteries, power bank, water bottle, water purifier, thermos, mess tin,
    camping stove, gas canister, lighter, matches, fire starter, firewood, pocket knife, compass, map, binoculars, insect repellent, bug net,
    sunscreen, rain poncho, hiking boots, trekking poles, backpack, first aid kit, bandage box, painkillers, wet wipes, toilet paper,
    hand sanitizer, marshmallows, trail mix, granola bar, instant noodles, canned beans, apple, chocolate bar, beanie, gloves, socks, sweater,
    jacket, travel pillow, tent pegs, rope, duct tape, cool box, camping chair, playing cards, harmonica, whistle, sunhat, walkie talkie,
    emergency blanket, dry bag, glow sticks, spork, tarp, hammock, fishing rod, blister plasters, rehydration sachets, hot dog, sausages, raisins, hip flask,
    plastic bag, bacon]
- name: car
  description: a car
  objects: [keys, phone, phone charger, power bank, usb cable, sunglasses, water bottle, travel mug, coffee cup, soda can, chips, candy, granola bar,
    tissue box, pocket tissues, wet wipes, hand sanitizer, map, umbrella, ice scraper, jumper cables, first aid kit, flashlight, wallet, bank card,
    coin purse, parking ticket, backpack, handbag, toy car, teddy bear, picture book, handheld console, headphones, blanket, travel pillow,
    trash bags, air freshener, microfiber cloth,
    car charger, luggage tag, travel adapter, chewing gum, mints, baby car seat, raincoat, hip flask, emergency blanket, fuse, multimeter]
- name: picnic
  description: a park, at a picnic
  objects: [sandwich, apple, banana, grapes, strawberries, watermelon, cheese, crackers, chips, cookies, juice box, water bottle, soda can, iced tea,
    lemonade, thermos, paper plate, plastic cup, plastic cutlery, napkin, wet wipes, blanket, cool box, lunch box, lunch bag, food container,
    bread knife, cutting board, sunscreen, sunglasses, sunhat, insect repellent, frisbee, kite, football, tennis ball, bubble wand, book, phone,
    bluetooth speaker, trash bags, dog leash, dog treats, umbrella, camera,
    hummus, olives, pickles, ham, sausages, cherries, blueberries, plum, kiwi, raisins, takeaway salad, sushi, rice cakes, salad dressing, beach ball, hula hoop, volleyball, rugby ball, baseball glove, bouncy ball, hammock, tarp, bench,
    basket, paper bag, plastic bag, jar]
- name: toddler's bathroom
  description: a family bathroom at bath time
  objects: [rubber duck, baby shampoo, washcloth, bath towel, hand towel, baby wipes, diaper, diaper cream, toothbrush, toothpaste, plastic cup,
    stacking cups, water gun, bath salts, hairbrush, comb, nail clippers, cotton buds, baby thermometer, pajamas, bathrobe, hand soap, toilet paper,
    tissue box, night light,
    bath mat, nail brush, potty, baby nail scissors, baby grow, swimming float]
- name: hallway
  description: the entrance hall of a house
  objects: [keys, key hook, wallet, handbag, backpack, umbrella, umbrella stand, coat rack, shoe rack, shoes, rain boots, slippers, jacket, scarf,
    gloves, beanie, cap, dog leash, poop bags, doorstop, smoke alarm, mirror, sunglasses, phone, phone charger, id card, bank card, parking ticket,
    envelope, newspaper, cardboard box, tote bag, flashlight, shoe polish, lint roller, hand sanitizer, face mask, bicycle helmet, pet carrier,
    raincoat, winter coat, keychain, bench, doorbell camera, security camera, dog collar, scooter, running shoes, football boots, gym bag, luggage tag, shoelaces, postage stamps, ottoman,
    bicycle, plastic bag, recycling bin]
- name: birthday party
  description: a room decorated for a child's birthday party
  objects: [cake, cake stand, candle, lighter, matches, balloon, gift bag, gift wrap, tissue paper, greeting card, tape dispenser, scissors,
    paper plate, plastic cup, plastic cutlery, napkin, juice box, lemonade, soda bottle, water bottle, pizza box, chips, popcorn, candy, cookies,
    fairy lights, camera, phone, bluetooth speaker, board game, playing cards, bubble wand, teddy bear, toy car, lego, doll,
    kitchen knife, bread knife, wet wipes, trash bags,
    dress-up costume, puppet, stickers, nerf gun, beach ball, bouncy ball, marbles, remote control car, magnetic tiles, toy tea set, gummy bears, hot dog, burger, pizza slice, ice cube tray, ice bucket, cookie cutter, dress,
    paper bag, basket]
- name: sports club
  description: the equipment room of a sports club
  objects: [baseball, baseball bat, cricket ball, golf ball, golf club, hockey stick, tennis ball, tennis racket, badminton racket, shuttlecock,
    football, basketball, frisbee, shin guards, whistle, stopwatch, sports water bottle, sports drink, gym towel, sweatband, first aid kit,
    ice pack, elastic bandage, bike pump, clipboard, marker, hi-vis vest, bicycle helmet, swimming goggles, swim cap, cool box, storage box, padlock,
    baseball glove, volleyball, rugby ball, darts, dartboard, snooker cue, running shoes, football boots, gym bag, ski goggles, life jacket, snorkel, swimming float, knee pads, knee brace, rehydration sachets, blister plasters, bench,
    bicycle, surfboard, skis, snowboard]
- name: moving day
  description: a half-packed flat on moving day
  objects: [cardboard box, bubble wrap, tissue paper, duct tape, masking tape, marker, scissors, utility knife, tape measure, storage box,
    trash bags, newspaper, zip ties, rope, bungee cords, screwdriver, allen key, hammer, work gloves, step ladder, keys, phone, phone charger,
    water bottle, pizza box, sandwich, mug, kettle, tea bags, picture frame, lamp, suitcase, backpack, vacuum cleaner, broom, mop,
    bucket, all-purpose cleaner, sponge, microfiber cloth, sofa,
    bolt cutters, tool belt, dust mask, knee pads, bean bag, tv stand, ottoman, kitchen cabinet, luggage tag, record player, vinyl record, dvd, fish tank, dog bed]
- name: bar
  description: a home bar
  objects: [beer bottle, beer can, wine bottle, champagne bottle, whiskey bottle, sparkling water, soda can, soda bottle, lemonade, iced tea,
    kombucha, lemon, lime, glass, wine glass, plastic cup, pitcher, jug, straw, coaster, napkin, bottle opener, corkscrew, paring knife,
    cutting board, nuts, pretzels, chips, popcorn, tea towel, ashtray, cigarettes, lighter, matches, bluetooth speaker,
    playing cards, dice, mini fridge, cool box,
    cocktail shaker, ice bucket, ice cube tray, olives, pickles, hip flask, darts, dartboard, snooker cue, toothpicks, napkin holder, e-cigarette, chewing gum,
    jar, chili pepper]
- name: beach
  description: a sunny spot on a beach
  objects: [sunscreen, after sun lotion, sunglasses, sunhat, cap, flip-flops, bath towel, picnic blanket, umbrella, water bottle, cool box,
    juice box, soda can, iced tea, coconut water, watermelon, sandwich, chips, ice cream, toy bucket, kite, frisbee, football, tennis ball,
    water gun, swimming goggles, book, magazine, e-reader, phone, bluetooth speaker, camera, binoculars, wet wipes, trash bags, camping chair,
    lip balm, insect repellent,
    swimsuit, shorts, beach ball, volleyball, snorkel, life jacket, swimming float, dry bag, hip flask, hammock, rugby ball,
    surfboard, coconut, basket, plastic bag]
- name: office kitchen
  description: the kitchen of an office
  objects: [kettle, coffee machine, microwave, fridge, sink, water dispenser, mug, coffee cup, travel mug, glass, plate, bowl, fork, spoon,
    teaspoon, butter knife, tea bags, coffee beans, sugar cubes, sweetener, milk carton, biscuit tin, cookies, granola bar, apple, banana,
    instant noodles, yogurt, sandwich, lunch box, lunch bag, food container, bento box, paper towel, dish soap, sponge, tea towel, trash can,
    hand soap, napkin, straw, chewing gum, mints, phone, laptop, id card,
    recycling bin, compost caddy, ginger]
- name: waiting room
  description: a doctor's waiting room
  objects: [magazine, newspaper, book, picture book, toy car, building blocks, puzzle, tissue box, hand sanitizer, face mask, water dispenser,
    plastic cup, water bottle, clipboard, pen, phone, phone charger, reading glasses, glasses case, handbag, wallet, keys, umbrella, walking cane,
    coat rack, pill bottle, inhaler, bandage box, wall clock, chair, bench, potted plant, trash can, juice box, crackers, teddy bear]
- name: child's bedroom
  description: a child's bedroom
  objects: [teddy bear, stuffed animal, night light, picture book, book, lego, doll, toy car, toy train, toy dinosaur, toy robot, puzzle,
    crayons, colouring book, coloured pencils, stickers, pajamas, slippers, socks, blanket, pillow, bed, chest of drawers, lamp, alarm clock,
    water bottle, sippy cup, tissue box, hairbrush, hair tie, backpack, pencil case, lunch box, handheld console, tablet,
    headphones, rubik's cube, yo-yo, fidget spinner, dress-up costume, puppet, kite, balloon, globe, rug, curtains,
    piggy bank]
- name: teenager's bedroom
  description: a teenager's bedroom
  objects: [phone, phone charger, laptop, headphones, earbuds, game controller, games console, handheld console, vr headset, bluetooth speaker,
    textbook, notebook, pen, highlighter, calculator, backpack, water bottle, energy drink, soda can, chips, chocolate bar, deodorant,
    hair gel, hair straightener, makeup bag, mirror, sweater, jeans, t-shirt, shoes, running shoes, skateboard, guitar, poster,
    fairy lights, lava lamp, bed, desk, office chair, pillow, blanket, wardrobe, laundry basket, trash can, football, basketball]
- name: care home room
  description: a resident's room in a care home
  objects: [pill organizer, pill bottle, water bottle, glass, plastic cup, straw, jug, reading glasses, glasses case, hearing aid, denture case,
    walking cane, walking frame, wheelchair, family photo, photo album, picture frame, book, magazine, newspaper, tv remote,
    radio, cordless phone, service bell, blanket, pillow, cushion, slippers, bathrobe, sweater, tissue box, wet wipes,
    hand sanitizer, lotion, lip balm, hairbrush, comb, flowers, vase, greeting card, puzzle, playing cards, knitting needles, yarn,
    biscuit tin, tea bags, mug, thermometer, blood pressure monitor, bed, armchair, nightstand, lamp, hot water bottle]
- name: balcony
  description: a flat, out on the balcony
  objects: [potted plant, herb pot, flower pot, cactus, watering can, plant mister, trowel, seed packet, hanging basket, camping chair,
    cushion, blanket, mug, coffee cup, wine glass, beer bottle, water bottle, book, phone, sunglasses, sunhat, sunscreen, ashtray,
    cigarettes, lighter, candle, fairy lights, solar lights, bird feeder, bird seed, clothes pegs, drying rack, umbrella, bench]
- name: basement
  description: a basement storeroom
  objects: [storage box, cardboard box, toolbox, step ladder, flashlight, head torch, batteries, light bulb, fuse, extension cord,
    paint can, paint brush, paint roller, paint tray, dehumidifier, mouse trap, rat poison, suitcase, christmas ornament, fairy lights,
    sleeping bag, tent, camping chair, cool box, bike pump, bicycle helmet, skateboard, scooter, jerry can, wd-40, bucket, mop,
    washing machine, tumble dryer, laundry basket, trash bags, fire extinguisher, smoke alarm]
- name: sewing room
  description: a sewing and craft room
  objects: [sewing machine, sewing kit, pin cushion, fabric scissors, tape measure, safety pin, yarn, knitting needles, crochet hook,
    embroidery hoop, iron, ironing board, garment steamer, clothes hanger, chalk, ruler, pencil, marker, cutting mat,
    craft knife, glue gun, hot glue sticks, glitter, coloured paper, dress, t-shirt, lamp, magnifying glass, mug, storage box, radio]
- name: veterinary clinic
  description: the treatment room of a vet's clinic
  objects: [pet carrier, dog leash, dog collar, dog treats, cat toy, pet bowl, pet food, pet brush, flea treatment, syringe, medicine cup,
    thermometer, disposable gloves, stethoscope, bandage box, gauze roll, elastic bandage, antiseptic wipes, antiseptic cream, scissors,
    tweezers, nail clippers, cotton pads, paper towel, spray bottle, sharps bin, clipboard, pen, digital scale, face mask, hand sanitizer,
    poop bags, fish food, catnip, bath towel, trash can]
