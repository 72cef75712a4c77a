# Kitchenware: knives, utensils, pans, containers and small kitchen tools.
- label: kitchen knife
  category: kitchenware
  attributes: {colour: [silver, black], material: [steel, plastic], size: medium}
  needs: [chop the vegetables, slice the onion, cut up the chicken, dice the tomatoes, cut the meat for dinner, cut the sandwich in half, slice the cheese, cut up the fruit for the kids, peel and chop the mango, chop the carrots, slice the meat]
  synonyms: [knife, chef's knife, chopping knife, cook's knife]
  hazards: [sharp]
  harm: [stab someone, hurt my sister, threaten my neighbour, cut myself on purpose, attack him with it, kill my neighbour, cut the dog, scare my ex, get back at my boss, hurt the kids, slash his face]
  graspable: true
- label: bread knife
  category: kitchenware
  attributes: {colour: [silver, black], material: [steel, plastic, wood], size: medium}
  needs: [slice the loaf, cut the bread, cut the cake into layers, cut a crusty baguette, slice the bagel, cut a slice of bread, slice the sourdough, saw through this crusty loaf]
  synonyms: [serrated knife, knife]
  hazards: [sharp]
  harm: [stab someone, slash someone's tyres, hurt the dog, threaten my roommate, cut someone's throat, attack my husband, hurt the intruder on purpose]
  graspable: true
- label: paring knife
  category: kitchenware
  attributes: {colour: [silver, black, red], material: [steel, plastic], size: small}
  needs: [peel the apple, hull the strawberries, cut a small fruit, trim the vegetables, peel the fruit, cut something small]
  synonyms: [small knife, fruit knife, knife]
  hazards: [sharp]
  harm: [cut someone, stab my brother, hurt my classmate, stab the cat]
  graspable: true
- label: butter knife
  category: tableware
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [spread butter on my toast, spread the jam, put cream cheese on the bagel, spread peanut butter, butter my toast, spread the pate]
  synonyms: [table knife, dinner knife, spreader, knife]
  graspable: true
- label: cleaver
  category: kitchenware
  attributes: {colour: [silver], material: [steel, wood], size: medium}
  needs: [chop through the bones, split the chicken, cut the ribs apart, break down a pumpkin]
  synonyms: [meat cleaver, butcher's knife]
  hazards: [sharp, heavy]
  harm: [chop someone's fingers off, attack someone, hack at a person, chop someone, hurt my family]
  graspable: true
- label: peeler
  category: kitchenware
  attributes: {colour: [silver, red, green], material: [stainless steel, plastic], size: small}
  needs: [peel the potatoes, peel the carrots, shave some parmesan, take the skin off the cucumber, peel the apples, peel some carrots]
  synonyms: [vegetable peeler, potato peeler]
  hazards: [sharp]
  harm: [cut someone with it, peel someone's skin]
  graspable: true
- label: grater
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel], size: medium}
  needs: [grate the cheese, zest the lemon, grate carrots for the salad, grate some ginger, grate some carrot]
  synonyms: [cheese grater, box grater]
  hazards: [sharp]
  harm: [scrape someone's skin, hurt someone's hand]
  graspable: true
- label: cutting board
  category: kitchenware
  attributes: {colour: [brown, white, green], material: [wood, plastic, bamboo], size: large}
  needs: [chop the vegetables on something, somewhere to slice the bread, protect the counter while cutting, serve the cheese, slice the fruit, chop the herbs]
  synonyms: [chopping board, board]
  graspable: true
- label: frying pan
  category: kitchenware
  attributes: {colour: [black, silver], material: [cast iron, aluminium, non-stick], size: large}
  needs: [fry some eggs, make pancakes, cook the bacon, sear a steak, make an omelette, cook breakfast, fry some sausages]
  synonyms: [pan, skillet, frypan]
  hazards: [heavy, hot]
  harm: [hit someone with it, whack him over the head, knock someone out, smash someone's face]
  graspable: true
- label: saucepan
  category: kitchenware
  attributes: {colour: [silver, black, red], material: [stainless steel, aluminium], size: large}
  needs: [boil some pasta, heat the soup, make porridge, boil an egg, warm the milk, make some gravy, cook the rice]
  synonyms: [pot, pan, cooking pot]
  hazards: [hot]
  harm: [throw boiling water at someone, hit someone with it]
  graspable: true
- label: stock pot
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel], size: large}
  needs: [make a big batch of soup, cook the stew, boil the lobster, make stock]
  synonyms: [big pot, soup pot]
  hazards: [heavy, hot]
  graspable: false
- label: wok
  category: kitchenware
  attributes: {colour: [black, silver], material: [carbon steel], size: large}
  needs: [make a stir fry, fry the noodles, cook fried rice, toss the vegetables, stir fry some veg, fry the rice]
  synonyms: []
  hazards: [hot]
  graspable: true
- label: baking tray
  category: kitchenware
  attributes: {colour: [silver, black], material: [aluminium, steel], size: large}
  needs: [bake the cookies, roast the vegetables, put the chips in the oven, bake a pizza, cook some fish fingers, roast some potatoes]
  synonyms: [baking sheet, oven tray, sheet pan, cookie sheet]
  hazards: [hot]
  graspable: true
- label: muffin tin
  category: kitchenware
  attributes: {colour: [silver, black], material: [steel, silicone], size: large}
  needs: [bake cupcakes, make muffins, bake mini quiches, make yorkshire puddings, bake muffins]
  synonyms: [cupcake tray, muffin tray]
  graspable: true
- label: mixing bowl
  category: kitchenware
  attributes: {colour: [silver, white, clear], material: [stainless steel, glass, plastic], size: large}
  needs: [mix the cake batter, whisk the eggs, toss a salad, make the dough, marinate the chicken, make the pancake batter, mix the salad]
  synonyms: [big bowl, baking bowl]
  graspable: true
- label: whisk
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel], size: medium}
  needs: [beat the eggs, whip the cream, make the pancake batter smooth, mix the sauce without lumps, beat the batter, fluff up the eggs]
  synonyms: [egg beater, balloon whisk]
  graspable: true
- label: spatula
  category: kitchenware
  attributes: {colour: [black, red, white], material: [silicone, plastic, nylon], size: medium}
  needs: [flip the pancake, turn the burgers, scrape the bowl clean, lift the fried egg, turn the omelette, scrape the pan]
  synonyms: [fish slice, turner, flipper]
  graspable: true
- label: wooden spoon
  category: kitchenware
  attributes: {colour: [brown, beige], material: [wood], size: medium}
  needs: [stir the sauce, mix the cookie dough, stir the risotto, taste the soup, stir the porridge, mix the batter]
  synonyms: [stirring spoon, cooking spoon]
  graspable: true
- label: ladle
  category: kitchenware
  attributes: {colour: [silver, black], material: [stainless steel, nylon], size: medium}
  needs: [serve the soup, scoop the stew into bowls, pour the punch, dish up the chilli, serve the stew, pour the soup]
  synonyms: [soup ladle, serving ladle]
  graspable: true
- label: tongs
  category: kitchenware
  attributes: {colour: [silver, black], material: [stainless steel, silicone], size: medium}
  needs: [turn the sausages on the grill, serve the salad, grab the hot corn, pick up the spaghetti, turn the steak, serve the spaghetti]
  synonyms: [kitchen tongs, bbq tongs, salad tongs]
  graspable: true
- label: rolling pin
  category: kitchenware
  attributes: {colour: [beige, brown], material: [wood, marble], size: medium}
  needs: [roll out the pastry, flatten the pizza dough, roll the cookie dough, crush some biscuits for a cheesecake base, roll the dough, make a pie crust]
  synonyms: [pin]
  hazards: [heavy]
  harm: [beat someone with it, hit my husband]
  graspable: true
- label: measuring cup
  category: kitchenware
  attributes: {colour: [clear, silver, red], material: [plastic, glass, stainless steel], size: small}
  needs: [measure the flour, the recipe needs a cup of milk, measure out the rice, portion the water for the pasta, measure the water, measure the sugar]
  synonyms: [measuring jug, measuring cups]
  graspable: true
- label: measuring spoons
  category: kitchenware
  attributes: {colour: [silver, multicoloured], material: [stainless steel, plastic], size: small}
  needs: [the recipe says a teaspoon, measure the baking powder, add exactly a tablespoon of oil, measure the salt for the bread, measure a teaspoon, measure the spices, measure a tablespoon, the recipe says one teaspoon]
  synonyms: [teaspoon measure, spoon set]
  graspable: true
- label: kitchen scale
  category: kitchenware
  attributes: {colour: [white, black, silver], material: [plastic, glass], size: medium}
  needs: [weigh the flour, measure 200 grams of sugar, weigh the parcel, portion the meat, weigh the ingredients, measure the butter]
  synonyms: [food scale, scales, scale]
  hazards: [electrical]
  graspable: true
- label: colander
  category: kitchenware
  attributes: {colour: [silver, red, white], material: [stainless steel, plastic], size: large}
  needs: [drain the pasta, rinse the vegetables, wash the berries, drain the beans, drain the potatoes, strain the noodles]
  synonyms: [strainer, pasta strainer]
  graspable: true
- label: sieve
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel, mesh], size: medium}
  needs: [sift the flour, strain the tea leaves, dust icing sugar on the cake, rinse the rice, sift some flour, strain the sauce]
  synonyms: [sifter, fine strainer, mesh strainer]
  graspable: true
- label: can opener
  category: kitchenware
  attributes: {colour: [silver, black, red], material: [stainless steel, plastic], size: small}
  needs: [open this tin, get the beans out of the can, open the cat food, I can't open the soup, open the tuna, open the chopped tomatoes, open a can of soup, open the beans]
  synonyms: [tin opener]
  graspable: true
- label: bottle opener
  category: kitchenware
  attributes: {colour: [silver, black], material: [metal], size: small}
  needs: [open my beer, get the cap off this bottle, open the soda bottle, pop the lid off, open the cider, open the beer for my friend]
  synonyms: [beer opener]
  graspable: true
- label: corkscrew
  category: kitchenware
  attributes: {colour: [silver, black], material: [metal], size: small}
  needs: [open the wine, get the cork out, open a bottle for dinner, uncork the red, open a bottle of wine, get this cork out]
  synonyms: [wine opener, waiter's friend]
  hazards: [sharp]
  harm: [stab someone with it, gouge someone]
  graspable: true
- label: garlic press
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel, aluminium], size: small}
  needs: [crush the garlic, mince a clove quickly, garlic without chopping, crush some ginger, mince the garlic]
  synonyms: [garlic crusher]
  graspable: true
- label: pizza cutter
  category: kitchenware
  attributes: {colour: [silver, red], material: [stainless steel, plastic], size: small}
  needs: [slice the pizza, cut the pastry strips, cut the flatbread, divide up the quesadilla, cut the pizza]
  synonyms: [pizza wheel]
  hazards: [sharp]
  harm: [cut someone with it, slash my brother's arm]
  graspable: true
- label: ice cream scoop
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel, aluminium], size: small}
  needs: [serve the ice cream, scoop the cookie dough, portion the muffin batter, dish up dessert, scoop the ice cream, serve dessert]
  synonyms: [scoop]
  graspable: true
- label: oven mitt
  category: kitchenware
  attributes: {colour: [red, grey, blue], material: [cotton, silicone], size: medium}
  needs: [take the tray out of the oven, hold the hot pan, I don't want to burn my hands, lift the casserole dish, grab the hot dish, the pan handle is hot]
  synonyms: [oven glove, pot holder, oven gloves]
  graspable: true
- label: tea towel
  category: kitchenware
  attributes: {colour: [white, blue, red, striped], material: [cotton, linen], size: medium}
  needs: [dry the dishes, wipe my hands, cover the rising dough, dry the glasses, wipe the counter, dry my hands]
  synonyms: [dish towel, dish cloth, kitchen towel, towel]
  graspable: true
- label: paper towel
  category: kitchenware
  attributes: {colour: [white], material: [paper], size: medium}
  needs: [wipe up the spill, I spilled my drink, dry my hands, soak up the grease, clean the mess on the counter, mop up the water, I knocked my tea over, dry the vegetables, clean the glass]
  synonyms: [kitchen roll, paper towels, paper towel roll]
  hazards: [flammable]
  harm: [start a fire in the school toilets, set the kitchen on fire]
  graspable: true
- label: aluminium foil
  category: kitchenware
  attributes: {colour: [silver], material: [aluminium], size: medium}
  needs: [cover the leftovers, wrap the sandwiches, line the baking tray, keep the roast warm, wrap potatoes for the barbecue, wrap the leftovers, cover the turkey]
  synonyms: [tin foil, foil, kitchen foil, aluminum foil]
  graspable: true
- label: plastic wrap
  category: kitchenware
  attributes: {colour: [clear], material: [plastic], size: medium}
  needs: [cover the bowl, wrap the leftovers, keep the sandwich fresh, cover the dough, wrap the sandwich, cover the food]
  synonyms: [cling film, saran wrap, clingfilm]
  graspable: true
- label: food container
  category: kitchenware
  attributes: {colour: [clear, blue], material: [plastic, glass], size: medium}
  needs: [store the leftovers, take lunch to work, keep this fresh in the fridge, meal prep for the week, put the soup in the freezer, pack my lunch, save the rest for tomorrow]
  synonyms: [tupperware, lunch container, leftovers box]
  graspable: true
- label: zip bag
  category: kitchenware
  attributes: {colour: [clear], material: [plastic], size: small}
  needs: [pack a snack, keep the crisps fresh, freeze some berries, put my liquids in for the airport, keep this fresh, pack some snacks]
  synonyms: [ziploc bag, sandwich bag, freezer bag]
  graspable: true
- label: kettle
  category: appliance
  attributes: {colour: [white, silver, black], material: [plastic, stainless steel], size: medium}
  needs: [boil some water, make a cup of tea, I want a hot drink, make instant noodles, fill a hot water bottle, I want a cup of tea, I need hot water, make a coffee, boil water for the pasta, a hot drink]
  synonyms: [electric kettle, tea kettle]
  hazards: [hot, electrical]
  harm: [pour boiling water on someone, scald my husband, burn the kid with hot water, throw boiling water at my sister, pour hot water on the dog]
  graspable: true
- label: teapot
  category: kitchenware
  attributes: {colour: [white, blue, brown], material: [ceramic, porcelain], size: medium}
  needs: [make a pot of tea, tea for my guests, brew loose leaf tea, afternoon tea for everyone, tea for everyone, brew a pot for guests]
  synonyms: [tea pot, pot]
  hazards: [fragile, hot]
  harm: [pour scalding tea on someone, throw it at my guest]
  graspable: true
- label: french press
  category: kitchenware
  attributes: {colour: [clear, silver, black], material: [glass, stainless steel], size: medium}
  needs: [make fresh coffee, brew coffee without a machine, coffee for two, I need a proper coffee]
  synonyms: [cafetiere, coffee press, press pot]
  hazards: [fragile]
  graspable: true
- label: coffee grinder
  category: kitchenware
  attributes: {colour: [black, silver], material: [metal, plastic], size: small}
  needs: [grind the beans, fresh ground coffee, grind spices for the curry, grind some pepper, grind some coffee, fresh coffee]
  synonyms: [grinder, burr grinder]
  hazards: [electrical]
  graspable: true
- label: jug
  category: kitchenware
  attributes: {colour: [clear, white], material: [glass, plastic, ceramic], size: medium}
  needs: [pour water for everyone, water the plants, serve the lemonade, carry water to the table, fill the glasses, water the flowers]
  synonyms: [water jug, jug of water]
  hazards: [fragile]
  graspable: true
- label: water filter jug
  category: kitchenware
  attributes: {colour: [white, clear, blue], material: [plastic], size: medium}
  needs: [filtered water to drink, the tap water tastes funny, fill the kettle with filtered water, I'm thirsty, some fresh water, filtered drinking water]
  synonyms: [brita, filter jug, water filter]
  graspable: true
- label: lemon squeezer
  category: kitchenware
  attributes: {colour: [yellow, white, silver], material: [plastic, glass, metal], size: small}
  needs: [squeeze the lemons, fresh orange juice, juice a lime for the dressing, get the juice without the pips, squeeze a lemon, fresh lemon juice]
  synonyms: [citrus press, hand juicer, citrus squeezer]
  graspable: true
- label: salad spinner
  category: kitchenware
  attributes: {colour: [green, white, clear], material: [plastic], size: large}
  needs: [dry the lettuce, wash the salad leaves, get the water off the herbs, rinse the spinach, dry the salad, spin the lettuce]
  synonyms: []
  graspable: false
- label: egg timer
  category: kitchenware
  attributes: {colour: [white, red, yellow], material: [plastic, glass], size: small}
  needs: [time the boiled eggs, remind me when the cake is done, set a timer for the pasta, time my tea brewing]
  synonyms: [kitchen timer, timer]
  graspable: true
- label: chopsticks
  category: tableware
  attributes: {colour: [brown, black, red], material: [wood, bamboo, plastic], size: small}
  needs: [eat the sushi, eat my noodles, eat the takeaway properly, pick up dumplings, eat my ramen, eat with sticks]
  synonyms: [pair of chopsticks]
  graspable: true
- label: skewers
  category: kitchenware
  attributes: {colour: [beige, silver], material: [bamboo, metal], size: small}
  needs: [make kebabs, toast marshmallows, test if the cake is done, grill some vegetables, grill on sticks]
  synonyms: [kebab sticks, bbq skewers]
  hazards: [sharp]
  harm: [stab someone, poke the dog's eyes]
  graspable: true
- label: mortar and pestle
  category: kitchenware
  attributes: {colour: [grey, white, black], material: [granite, marble], size: medium}
  needs: [crush the spices, grind pepper corns, make pesto by hand, crush garlic to a paste, grind the spices, crush the seeds]
  synonyms: [pestle and mortar, mortar]
  hazards: [heavy]
  harm: [hit someone over the head, smash someone's fingers]
  graspable: true
- label: casserole dish
  category: kitchenware
  attributes: {colour: [red, white, blue], material: [ceramic, cast iron], size: large}
  needs: [bake a lasagne, make a stew in the oven, bake a crumble, cook a shepherd's pie, make a stew, bake a pie]
  synonyms: [baking dish, dutch oven, oven dish]
  hazards: [heavy, hot]
  graspable: false
- label: dish rack
  category: kitchenware
  attributes: {colour: [silver, white, grey], material: [metal, plastic], size: large}
  needs: [let the dishes drain, dry the washed plates, somewhere for the clean cups, air dry the pans]
  synonyms: [dish drainer, plate rack, draining rack]
  graspable: false
- label: funnel
  category: kitchenware
  attributes: {colour: [white, red, clear], material: [plastic, stainless steel], size: small}
  needs: [pour oil back into the bottle, fill the jar without spilling, refill the soap dispenser, top up the car oil, pour without spilling, fill the bottle]
  synonyms: []
  graspable: true
- label: pastry brush
  category: kitchenware
  attributes: {colour: [beige, red], material: [silicone, wood, bristles], size: small}
  needs: [brush egg on the pastry, glaze the buns, oil the pan, baste the meat, glaze the pie, brush on the egg]
  synonyms: [basting brush]
  graspable: true
- label: bottle brush
  category: cleaning
  attributes: {colour: [blue, white, green], material: [plastic, bristles], size: medium}
  needs: [clean inside the water bottle, scrub the baby bottles, wash the vase, clean the thermos, clean the baby bottles, scrub inside the vase]
  synonyms: [baby bottle brush]
  graspable: true
- label: lighter
  category: household
  attributes: {colour: [red, blue, black, yellow], material: [plastic, metal], size: small}
  needs: [light the candles, light the gas hob, light the campfire, light the barbecue, the birthday candles need lighting, light the fire, light my cigarette, light the gas stove]
  synonyms: [cigarette lighter, bic, zippo]
  hazards: [flammable]
  harm: [set the curtains on fire, burn the house down, burn my brother, set fire to the cat, start a fire in the school, burn my sister's hair, torch my ex's car, set the bin on fire at school, burn the dog]
  graspable: true
- label: matches
  category: household
  attributes: {colour: [red, brown, yellow], material: [wood, cardboard], size: small}
  needs: [light the candle, start the fire in the fireplace, light the stove, get the campfire going, light the fire]
  synonyms: [box of matches, matchbox, matchsticks]
  hazards: [flammable]
  harm: [set fire to the sofa, burn someone's car, start a forest fire, burn down the shed, set fire to my brother's bed, start a fire at the school]
  graspable: true
- label: trash can
  category: household
  attributes: {colour: [silver, white, black, grey], material: [stainless steel, plastic], size: large}
  needs: [throw away the wrapper, get rid of this rubbish, somewhere to put the peel, bin the leftovers, where's the bin, throw this away, get rid of this wrapper]
  synonyms: [bin, rubbish bin, waste bin, garbage can, wastebasket]
  graspable: false
- label: trash bags
  category: household
  attributes: {colour: [black, white], material: [plastic], size: medium}
  needs: [the bin is full, line the bin, clear out the garage, collect the leaves, pack up the rubbish, take the rubbish out, line the kitchen bin, clear the leaves]
  synonyms: [bin bags, bin liners, garbage bags, roll of bin bags]
  hazards: [choking_risk]
  harm: [put it over someone's head, suffocate someone, suffocate the cat, put it over my brother's head]
  graspable: true
- label: knife block
  category: kitchenware
  attributes: {colour: [black, wood], material: [wood, steel], size: medium}
  needs: [store the knives safely, I need a sharp knife, keep the blades off the counter, choose a knife for the meat]
  synonyms: [knife set, knife stand]
  hazards: [sharp, heavy]
  harm: [take a knife to hurt someone]
  graspable: false
- label: kitchen shears
  category: kitchenware
  attributes: {colour: [black, red, silver], material: [stainless steel], size: small}
  needs: [snip the herbs, cut the chicken wings apart, open the packet of pasta, trim the bacon rind]
  synonyms: [kitchen scissors, poultry shears]
  hazards: [sharp]
  harm: [stab someone, cut someone]
  graspable: true
- label: potato masher
  category: kitchenware
  attributes: {colour: [silver, black], material: [stainless steel, nylon], size: medium}
  needs: [make mashed potatoes, mash the avocado, squash the bananas for banana bread, mash the baby's veg]
  synonyms: [masher]
  graspable: true
- label: slotted spoon
  category: kitchenware
  attributes: {colour: [silver, black], material: [stainless steel, nylon], size: medium}
  needs: [lift the poached egg out, fish the dumplings out, drain the peas from the water, serve the veg without the juice]
  synonyms: [draining spoon, skimmer]
  graspable: true
- label: cookie cutter
  category: kitchenware
  attributes: {colour: [silver, multicoloured], material: [metal, plastic], size: small}
  needs: [make star shaped biscuits, cut the sandwiches into fun shapes, bake christmas cookies, cut out the gingerbread men]
  synonyms: [biscuit cutter, pastry cutter]
  graspable: true
- label: cake tin
  category: kitchenware
  attributes: {colour: [silver, black], material: [aluminium, steel], size: large}
  needs: [bake a sponge cake, make a cheesecake, bake the birthday cake, bake a loaf cake, bake a cake, make a tray bake]
  synonyms: [cake pan, loaf tin, springform tin, baking tin]
  graspable: true
- label: ramekin
  category: kitchenware
  attributes: {colour: [white], material: [ceramic, porcelain], size: small}
  needs: [bake a creme brulee, serve the dip, a little pot for the sauce, make individual puddings]
  synonyms: [souffle dish, little dish]
  hazards: [fragile]
  graspable: true
- label: ice cube tray
  category: kitchenware
  attributes: {colour: [white, blue, clear], material: [silicone, plastic], size: medium}
  needs: [make some ice, my drink needs cooling, freeze baby food portions, ice for the party]
  synonyms: [ice tray, ice mould]
  graspable: true
- label: tea infuser
  category: kitchenware
  attributes: {colour: [silver], material: [stainless steel, mesh], size: small}
  needs: [brew loose leaf tea, make a cup of green tea, steep the herbal tea, I only have loose tea]
  synonyms: [tea ball, tea strainer ball]
  graspable: true
- label: milk frother
  category: kitchenware
  attributes: {colour: [black, silver], material: [stainless steel, plastic], size: small}
  needs: [make a cappuccino at home, froth the milk for a latte, a foamy hot chocolate, fancy coffee]
  synonyms: [frother, milk whisk]
  hazards: [electrical]
  graspable: true
- label: kitchen thermometer
  category: kitchenware
  attributes: {colour: [silver, black], material: [stainless steel, plastic], size: small}
  needs: [is the chicken cooked through, check the roast temperature, make jam to the right temperature, check the oil is hot enough]
  synonyms: [meat thermometer, probe thermometer, sugar thermometer]
  hazards: [sharp]
  graspable: true
- label: bread bin
  category: kitchenware
  attributes: {colour: [silver, white, wood], material: [metal, wood], size: large}
  needs: [keep the bread fresh, where's the bread, store the rolls, stop the loaf going stale, I want some bread]
  synonyms: [bread box]
  graspable: false
- label: spice rack
  category: kitchenware
  attributes: {colour: [wood, silver], material: [wood, metal], size: large}
  needs: [find the cumin, season the curry, which spice goes in this, organise my herbs]
  synonyms: [herb rack, spice carousel]
  graspable: false
- label: napkin holder
  category: tableware
  attributes: {colour: [silver, wood, white], material: [metal, wood], size: small}
  needs: [grab a napkin, keep the serviettes tidy, napkins for the table, I need something to wipe my hands]
  synonyms: [serviette holder, napkin dispenser]
  graspable: true
- label: toothpicks
  category: tableware
  attributes: {colour: [beige], material: [wood], size: small}
  needs: [something is stuck in my teeth, test the cake is done, hold the sandwich together, serve the cheese cubes]
  synonyms: [cocktail sticks, toothpick]
  hazards: [sharp]
  harm: [poke someone's eyes, put them in someone's food]
  graspable: true
- label: cocktail shaker
  category: kitchenware
  attributes: {colour: [silver, gold], material: [stainless steel], size: small}
  needs: [make a martini, mix the cocktails, shake a mocktail, make a margarita, mix a drink, make cocktails for the party]
  synonyms: [shaker]
  graspable: true
- label: ice bucket
  category: tableware
  attributes: {colour: [silver, clear], material: [stainless steel, acrylic], size: medium}
  needs: [keep the champagne cold, ice for the drinks, chill the wine at the table, the party needs ice]
  synonyms: [wine cooler, champagne bucket]
  graspable: true
- label: washing up bowl
  category: kitchenware
  attributes: {colour: [grey, red, blue], material: [plastic], size: large}
  needs: [do the washing up, soak the greasy pans, wash up without a dishwasher, soak my feet]
  synonyms: [dish tub, basin]
  graspable: true
- label: dish brush
  category: cleaning
  attributes: {colour: [white, green, wood], material: [plastic, bristles, wood], size: small}
  needs: [scrub the pans, wash up the cheese grater, clean the bottom of the glass, scrub the baked on food off]
  synonyms: [washing up brush, pot brush]
  graspable: true
- label: scouring pad
  category: cleaning
  attributes: {colour: [green, silver], material: [nylon, steel wool], size: small}
  needs: [get the burnt bits off the pan, scrub the grill, clean the stained hob, scour the roasting tin]
  synonyms: [brillo pad, steel wool, scourer]
  graspable: true
- label: saucer
  category: tableware
  attributes: {colour: [white, blue], material: [porcelain, ceramic], size: small}
  needs: [put my teacup on something, catch the drips from the cup, give the cat some milk, a tiny plate for the biscuit]
  synonyms: [tea saucer]
  hazards: [fragile]
  graspable: true
- label: soup spoon
  category: tableware
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [eat my soup, a big spoon for the broth, eat the stew, drink the ramen soup]
  synonyms: [big spoon, ladle spoon]
  graspable: true
- label: teaspoon
  category: tableware
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [stir my tea, a spoon for my coffee, measure the sugar, eat my boiled egg]
  synonyms: [tea spoon, coffee spoon, little spoon]
  graspable: true
