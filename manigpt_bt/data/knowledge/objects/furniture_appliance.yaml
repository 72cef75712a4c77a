# Furniture and large appliances: a detector sees them, the arm cannot pick them up.
# They matter for dialogue: a person may ask for them, and the robot must say it cannot.
- label: sofa
  category: furniture
  attributes: {colour: [grey, blue, brown, beige], material: [fabric, leather], size: large}
  needs: [somewhere to sit, I want to lie down, put my feet up, watch tv comfortably, sit on the couch, relax]
  synonyms: [couch, settee, sofa bed]
  hazards: [heavy]
  graspable: false
- label: armchair
  category: furniture
  attributes: {colour: [green, grey, brown, red], material: [fabric, leather], size: large}
  needs: [somewhere comfy to read, sit down for a bit, my legs are tired, a seat by the fire, I need to sit down, a comfy seat]
  synonyms: [easy chair, recliner, lounge chair]
  hazards: [heavy]
  graspable: false
- label: chair
  category: furniture
  attributes: {colour: [brown, black, white], material: [wood, plastic, metal], size: large}
  needs: [somewhere to sit, my feet hurt from standing, sit at the table, take a seat, I need a seat, sit at the desk]
  synonyms: [dining chair, seat, kitchen chair]
  graspable: false
- label: office chair
  category: furniture
  attributes: {colour: [black, grey], material: [mesh, plastic, fabric], size: large}
  needs: [sit at my desk, my back hurts from the stool, a comfortable seat for work, adjust my seat height, a chair for work]
  synonyms: [desk chair, swivel chair, computer chair]
  graspable: false
- label: stool
  category: furniture
  attributes: {colour: [wood, black, white], material: [wood, metal], size: large}
  needs: [sit at the counter, reach the high cupboard, a seat at the bar, somewhere to perch]
  synonyms: [bar stool, step stool, perch stool]
  graspable: false
- label: table
  category: furniture
  attributes: {colour: [brown, white, black], material: [wood, glass, metal], size: large}
  needs: [somewhere to put my plate, eat dinner together, lay out the puzzle, a surface to work on, somewhere to put this, put the food down]
  synonyms: [dining table, kitchen table]
  hazards: [heavy]
  graspable: false
- label: coffee table
  category: furniture
  attributes: {colour: [brown, white, black], material: [wood, glass], size: large}
  needs: [put my drink down, somewhere for the snacks, put my feet up, a place for the magazines, put my cup down, somewhere for my feet]
  synonyms: [low table, side table]
  hazards: [heavy]
  graspable: false
- label: desk
  category: furniture
  attributes: {colour: [white, brown, black], material: [wood, metal], size: large}
  needs: [somewhere to do my homework, work from home, set up my computer, write my letters, a place to work, set up my laptop]
  synonyms: [writing desk, work desk, computer desk]
  hazards: [heavy]
  graspable: false
- label: bed
  category: furniture
  attributes: {colour: [white, grey, wood], material: [wood, fabric, metal], size: large}
  needs: [I'm exhausted, I want to go to sleep, have a nap, lie down with my headache, I'm so sleepy, I need a lie down]
  synonyms: [double bed, single bed, mattress]
  hazards: [heavy]
  graspable: false
- label: hospital bed
  category: furniture
  attributes: {colour: [white, grey], material: [steel, plastic], size: large}
  needs: [sit the patient up, raise the head of the bed, the patient needs to rest, lower the bed rail]
  synonyms: [ward bed, adjustable bed]
  hazards: [heavy]
  graspable: false
- label: bookshelf
  category: furniture
  attributes: {colour: [white, wood, black], material: [wood], size: large}
  needs: [put my books away, find something to read, somewhere for the photo frames, store the files]
  synonyms: [bookcase, shelves, shelving unit]
  hazards: [heavy]
  graspable: false
- label: wardrobe
  category: furniture
  attributes: {colour: [white, wood], material: [wood], size: large}
  needs: [hang up my clothes, put my coat away, get dressed for work, find my jumper, put my clothes away, get dressed]
  synonyms: [closet, armoire]
  hazards: [heavy]
  graspable: false
- label: chest of drawers
  category: furniture
  attributes: {colour: [white, wood], material: [wood], size: large}
  needs: [put the socks away, store the baby clothes, find clean underwear, tidy the bedroom]
  synonyms: [dresser, drawers]
  hazards: [heavy]
  graspable: false
- label: nightstand
  category: furniture
  attributes: {colour: [white, wood, black], material: [wood], size: large}
  needs: [put my glasses by the bed, somewhere for my phone at night, keep water by the bed, put my book down, put my book by the bed, somewhere for my glasses at night]
  synonyms: [bedside table, night table, bedside cabinet]
  graspable: false
- label: filing cabinet
  category: furniture
  attributes: {colour: [grey, black, white], material: [steel], size: large}
  needs: [file the contracts, find the old invoices, store the paperwork, lock away the documents]
  synonyms: [file cabinet, filing drawers]
  hazards: [heavy]
  graspable: false
- label: shoe rack
  category: furniture
  attributes: {colour: [black, wood, white], material: [metal, wood], size: large}
  needs: [put my shoes away, the hallway is full of shoes, find my trainers, tidy the boots, tidy the shoes]
  synonyms: [shoe shelf, shoe stand]
  graspable: false
- label: coat rack
  category: furniture
  attributes: {colour: [black, wood], material: [wood, metal], size: large}
  needs: [hang my coat up, where do I put my jacket, hang the umbrella, a place for the scarves, hang my coat, somewhere for my jacket]
  synonyms: [coat stand, hat stand, coat hooks]
  graspable: false
- label: mirror
  category: furniture
  attributes: {colour: [silver, gold, black], material: [glass, wood], size: large}
  needs: [check my outfit, how does my hair look, fix my tie, see if this dress suits me, look at myself, check my hair]
  synonyms: [wall mirror, full length mirror, looking glass]
  hazards: [fragile, heavy]
  graspable: false
- label: rug
  category: furniture
  attributes: {colour: [red, beige, grey, multicoloured], material: [wool, cotton], size: large}
  needs: [the floor is cold under my feet, make the room cosy, somewhere for the kids to play on the floor, cover the stain on the carpet, warm under my feet]
  synonyms: [carpet, mat, floor rug]
  graspable: false
- label: curtains
  category: furniture
  attributes: {colour: [beige, blue, grey, white], material: [fabric, linen], size: large}
  needs: [the sun is in my eyes, block out the light to sleep, some privacy from the street, keep the draught out, it's too bright, close the curtains for privacy]
  synonyms: [drapes, blinds]
  hazards: [flammable]
  graspable: false
- label: fridge
  category: appliance
  attributes: {colour: [white, silver, black], material: [steel, plastic], size: large}
  needs: [keep the milk cold, put the leftovers away, get a cold drink, chill the wine, get something cold, put the milk away]
  synonyms: [refrigerator, fridge freezer, freezer]
  hazards: [heavy, electrical]
  graspable: false
- label: microwave
  category: appliance
  attributes: {colour: [white, silver, black], material: [steel, glass], size: large}
  needs: [heat up my lunch, warm my coffee up, defrost the chicken, reheat the soup, make popcorn, heat my food, warm up my coffee]
  synonyms: [microwave oven]
  hazards: [electrical, hot]
  graspable: false
- label: oven
  category: appliance
  attributes: {colour: [silver, black, white], material: [steel, glass], size: large}
  needs: [bake a cake, roast the chicken, cook the pizza, heat the lasagne, bake something, heat up dinner]
  synonyms: [cooker, stove, range]
  hazards: [hot, heavy]
  graspable: false
- label: toaster
  category: appliance
  attributes: {colour: [silver, red, white, black], material: [steel, plastic], size: medium}
  needs: [I want some toast, toast the bagel, warm up the crumpets, make breakfast quickly, toast my sandwich]
  synonyms: [pop-up toaster]
  hazards: [hot, electrical]
  harm: [throw it in the bath with someone]
  graspable: false
- label: coffee machine
  category: appliance
  attributes: {colour: [black, silver, red], material: [plastic, steel], size: large}
  needs: [I need a coffee, make an espresso, I can't wake up, make a cappuccino for my guest, make me a coffee, I need an espresso]
  synonyms: [coffee maker, espresso machine, nespresso, coffee pot]
  hazards: [hot, electrical]
  graspable: false
- label: blender
  category: appliance
  attributes: {colour: [black, silver, clear], material: [plastic, glass, steel], size: medium}
  needs: [make a smoothie, blend the soup, make a milkshake, crush some ice, puree the baby food]
  synonyms: [liquidiser, smoothie maker, nutribullet]
  hazards: [sharp, electrical]
  graspable: false
- label: food processor
  category: appliance
  attributes: {colour: [white, black, silver], material: [plastic, steel], size: large}
  needs: [chop lots of onions fast, make pastry, grate a pile of cheese, make hummus]
  synonyms: [magimix, chopper]
  hazards: [sharp, electrical]
  graspable: false
- label: stand mixer
  category: appliance
  attributes: {colour: [red, silver, white, blue], material: [metal], size: large}
  needs: [knead the bread dough, whip the egg whites, make a big cake, cream the butter and sugar]
  synonyms: [kitchenaid, food mixer, mixer]
  hazards: [heavy, electrical]
  graspable: false
- label: hand mixer
  category: appliance
  attributes: {colour: [white, black, red], material: [plastic, steel], size: medium}
  needs: [whip the cream, beat the cake batter, make meringue, mix the mashed potato]
  synonyms: [electric whisk, hand whisk]
  hazards: [electrical]
  graspable: true
- label: rice cooker
  category: appliance
  attributes: {colour: [white, silver], material: [plastic, steel], size: large}
  needs: [cook rice for dinner, make perfect rice, steam some vegetables, keep the rice warm]
  synonyms: []
  hazards: [hot, electrical]
  graspable: false
- label: slow cooker
  category: appliance
  attributes: {colour: [black, silver, red], material: [ceramic, steel], size: large}
  needs: [make a stew while I'm at work, cook the pulled pork, make chilli for the party, keep the soup warm, cook a stew, dinner ready when I get home]
  synonyms: [crock pot, crockpot]
  hazards: [hot, heavy, electrical]
  graspable: false
- label: air fryer
  category: appliance
  attributes: {colour: [black, white], material: [plastic], size: large}
  needs: [make chips without oil, cook the chicken wings, reheat the pizza crispy, a quick dinner, cook something crispy, heat up the frozen chips]
  synonyms: [airfryer]
  hazards: [hot, electrical]
  graspable: false
- label: dishwasher
  category: appliance
  attributes: {colour: [white, silver], material: [steel], size: large}
  needs: [wash all these plates, load the dirty dishes, clean the glasses, I don't want to wash up, the sink is full of dishes, wash the cups]
  synonyms: [dish washer]
  hazards: [heavy, electrical]
  graspable: false
- label: washing machine
  category: appliance
  attributes: {colour: [white, silver], material: [steel, plastic], size: large}
  needs: [wash my clothes, put a load of laundry on, clean the muddy kit, wash the bedding, do the laundry]
  synonyms: [washer, washer machine]
  hazards: [heavy, electrical]
  graspable: false
- label: tumble dryer
  category: appliance
  attributes: {colour: [white, silver], material: [steel], size: large}
  needs: [dry the clothes quickly, the washing is still damp, it's raining and I need dry clothes, fluff up the towels, dry the washing, dry my clothes quickly]
  synonyms: [dryer, clothes dryer]
  hazards: [heavy, electrical, hot]
  graspable: false
- label: sink
  category: furniture
  attributes: {colour: [silver, white], material: [stainless steel, ceramic], size: large}
  needs: [wash my hands, rinse the vegetables, fill the kettle, wash up the pan, rinse the dishes]
  synonyms: [kitchen sink, basin, washbasin]
  graspable: false
- label: toilet
  category: furniture
  attributes: {colour: [white], material: [ceramic], size: large}
  needs: [I need the loo, where's the bathroom, I need to pee, take the toddler to the potty]
  synonyms: [loo, wc, lavatory]
  graspable: false
- label: bathtub
  category: furniture
  attributes: {colour: [white], material: [acrylic, ceramic], size: large}
  needs: [have a relaxing bath, bath the kids, soak my aching muscles, wash the dog, I want a soak]
  synonyms: [bath, tub]
  graspable: false
- label: air purifier
  category: appliance
  attributes: {colour: [white, grey], material: [plastic], size: large}
  needs: [the air is stuffy, my allergies are bad indoors, get rid of the smoke smell, clean the dust from the air, the room smells of smoke, I keep sneezing indoors]
  synonyms: [air cleaner, air filter]
  hazards: [electrical]
  graspable: false
- label: humidifier
  category: appliance
  attributes: {colour: [white, clear, blue], material: [plastic], size: medium}
  needs: [the air is so dry, my throat is dry in the morning, the baby has a stuffy nose, my skin feels dry indoors]
  synonyms: [diffuser, mist maker]
  hazards: [electrical]
  graspable: true
- label: dehumidifier
  category: appliance
  attributes: {colour: [white, grey], material: [plastic], size: large}
  needs: [there's mould on the wall, the room feels damp, the clothes won't dry indoors, condensation on the windows, it's damp in here, the walls are mouldy]
  synonyms: []
  hazards: [electrical, heavy]
  graspable: false
- label: sewing machine
  category: appliance
  attributes: {colour: [white, blue], material: [plastic, metal], size: large}
  needs: [sew the curtains, hem the trousers, make a costume, repair the ripped seam]
  synonyms: []
  hazards: [sharp, electrical, heavy]
  graspable: false
- label: water dispenser
  category: appliance
  attributes: {colour: [white, blue], material: [plastic], size: large}
  needs: [I'm thirsty, fill my water bottle, a cold drink of water, get some hot water for tea]
  synonyms: [water cooler, drinking fountain]
  graspable: false
- label: vending machine
  category: appliance
  attributes: {colour: [red, black], material: [steel, glass], size: large}
  needs: [get a snack, buy a drink, I'm hungry and the shop is closed, something sweet on my break]
  synonyms: [snack machine]
  hazards: [heavy]
  graspable: false
- label: whiteboard
  category: office
  attributes: {colour: [white], material: [melamine, aluminium], size: large}
  needs: [sketch out the plan, explain the maths problem, brainstorm with the team, write the weekly menu]
  synonyms: [dry erase board, white board]
  graspable: false
- label: photocopier
  category: office
  attributes: {colour: [white, grey], material: [plastic], size: large}
  needs: [make copies of the handout, copy my passport, print thirty copies, scan and email this]
  synonyms: [copier, copy machine, xerox]
  hazards: [heavy, electrical]
  graspable: false
- label: paper shredder
  category: office
  attributes: {colour: [black, grey], material: [plastic], size: large}
  needs: [destroy old bank statements, get rid of confidential papers, shred the junk mail, dispose of the old payslips, shred these papers, destroy the documents]
  synonyms: [shredder]
  hazards: [sharp, electrical]
  graspable: false
- label: fireplace
  category: furniture
  attributes: {colour: [black, white, brick], material: [brick, stone, iron], size: large}
  needs: [it's cold tonight, warm up the living room, toast marshmallows, a cosy fire]
  synonyms: [hearth, log burner, wood stove]
  hazards: [hot]
  graspable: false
- label: radiator
  category: furniture
  attributes: {colour: [white], material: [steel], size: large}
  needs: [dry my gloves, warm my hands, the room is chilly, warm the towels]
  synonyms: [heating, rad]
  hazards: [hot]
  graspable: false
- label: treadmill
  category: sports
  attributes: {colour: [black, grey], material: [steel, rubber], size: large}
  needs: [go for a run indoors, it's raining and I want to jog, do my cardio, warm up before weights]
  synonyms: [running machine]
  hazards: [heavy, electrical]
  graspable: false
- label: exercise bike
  category: sports
  attributes: {colour: [black, grey], material: [steel, plastic], size: large}
  needs: [do a spin session, cardio without leaving home, warm up my legs, get my heart rate up]
  synonyms: [spin bike, stationary bike, peloton]
  hazards: [heavy]
  graspable: false
- label: piano
  category: musical instrument
  attributes: {colour: [black, brown, white], material: [wood], size: large}
  needs: [practise my scales, play a song, accompany the singers, learn for my grade exam]
  synonyms: [upright piano, grand piano]
  hazards: [heavy]
  graspable: false
- label: barbecue
  category: appliance
  attributes: {colour: [black, silver, red], material: [steel, cast iron], size: large}
  needs: [grill the burgers, cook sausages outside, a summer party in the garden, char the corn cobs, cook outside, grill some meat]
  synonyms: [bbq, grill, barbie]
  hazards: [hot, heavy]
  graspable: false
- label: bench
  category: furniture
  attributes: {colour: [wood, black], material: [wood, metal], size: large}
  needs: [sit down in the hallway, somewhere to put my shoes on, a seat in the garden, rest my legs]
  synonyms: [seat bench, garden bench, hall bench]
  hazards: [heavy]
  graspable: false
- label: bean bag
  category: furniture
  attributes: {colour: [grey, red, blue], material: [fabric, polystyrene beads], size: large}
  needs: [a comfy seat for gaming, lounge on the floor, somewhere for the kids to sit, a chill corner]
  synonyms: [beanbag, bean bag chair]
  graspable: false
- label: ottoman
  category: furniture
  attributes: {colour: [grey, brown, velvet], material: [fabric, leather], size: large}
  needs: [put my feet up, an extra seat for a guest, store the blankets, rest my legs]
  synonyms: [footstool, pouffe, footrest]
  graspable: false
- label: tv stand
  category: furniture
  attributes: {colour: [black, wood, white], material: [wood, glass], size: large}
  needs: [put the tv on something, store the games console, hide the cables, keep the dvds]
  synonyms: [tv cabinet, media unit]
  hazards: [heavy]
  graspable: false
- label: changing table
  category: furniture
  attributes: {colour: [white, wood], material: [wood], size: large}
  needs: [change the baby, a safe place for nappy changes, store the nappies and wipes, dress the baby]
  synonyms: [changing unit, baby changer]
  graspable: false
- label: dressing table
  category: furniture
  attributes: {colour: [white, wood], material: [wood, glass], size: large}
  needs: [do my make-up, sit and do my hair, put on my jewellery, get ready for the evening]
  synonyms: [vanity table, vanity]
  graspable: false
- label: kitchen cabinet
  category: furniture
  attributes: {colour: [white, wood, grey], material: [wood, mdf], size: large}
  needs: [put the plates away, where are the glasses kept, store the tins, find the spices]
  synonyms: [cupboard, kitchen cupboard, cabinet]
  graspable: false
- label: air conditioner
  category: appliance
  attributes: {colour: [white], material: [plastic, metal], size: large}
  needs: [it's boiling hot in here, cool the bedroom down, the heat is unbearable, I can't sleep in this heat]
  synonyms: [air con, ac unit, aircon]
  hazards: [heavy, electrical]
  graspable: false
- label: robot vacuum
  category: appliance
  attributes: {colour: [black, white], material: [plastic], size: large}
  needs: [clean the floor while I'm out, the crumbs under the table, pick up the pet hair, keep the floors tidy]
  synonyms: [roomba, robotic vacuum, robot hoover]
  hazards: [electrical]
  graspable: false
- label: sandwich toaster
  category: appliance
  attributes: {colour: [black, silver, red], material: [plastic, steel], size: medium}
  needs: [make a toastie, a hot cheese sandwich, melt the cheese in my panini, a quick hot lunch]
  synonyms: [toastie maker, panini press, sandwich maker]
  hazards: [hot, electrical]
  graspable: false
- label: juicer
  category: appliance
  attributes: {colour: [silver, black, white], material: [plastic, steel], size: large}
  needs: [make fresh orange juice, juice some carrots, a green juice in the morning, use up the apples]
  synonyms: [juice extractor, juicing machine]
  hazards: [sharp, electrical]
  graspable: false
- label: waffle maker
  category: appliance
  attributes: {colour: [black, silver], material: [steel, non-stick], size: medium}
  needs: [make waffles for breakfast, a sunday brunch treat, waffles with ice cream, the kids want waffles]
  synonyms: [waffle iron]
  hazards: [hot, electrical]
  graspable: false
- label: garment steamer
  category: appliance
  attributes: {colour: [white, black, pink], material: [plastic], size: medium}
  needs: [get the creases out of my dress, freshen the curtains, quickly de-wrinkle my shirt, steam the suit]
  synonyms: [clothes steamer, handheld steamer]
  hazards: [hot, electrical]
  graspable: true
- label: ceiling fan
  category: appliance
  attributes: {colour: [white, wood, silver], material: [metal, wood], size: large}
  needs: [it's too hot in here, keep the air moving, cool the bedroom, turn on the fan]
  synonyms: [overhead fan]
  hazards: [electrical]
  graspable: false
