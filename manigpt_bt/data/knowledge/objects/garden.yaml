# Garden, greenhouse and potting-shed things.
- label: watering can
  category: garden
  attributes: {colour: [green, silver, red], material: [plastic, galvanised steel], size: large}
  needs: [the plants look thirsty, water the tomatoes, the seedlings are drying out, water the hanging baskets, the soil is dry, the plants need water, water the flowers, the garden is dry, water the plants, the flowers are wilting, give the plants a drink, the plants are dry]
  synonyms: [watering pot]
  graspable: true
- label: plant mister
  category: garden
  attributes: {colour: [clear, green, brass], material: [plastic, glass, brass], size: small}
  needs: [the fern likes humidity, mist the orchid, spritz the seedlings, the leaves look crispy, spray the plants, mist the leaves]
  synonyms: [plant sprayer, mist sprayer]
  graspable: true
- label: trowel
  category: garden
  attributes: {colour: [green, silver, red], material: [steel, wood], size: small}
  needs: [plant the bulbs, dig a small hole, repot the plant, dig out the weeds in the border, plant some flowers]
  synonyms: [garden trowel, hand trowel]
  graspable: true
- label: hand fork
  category: garden
  attributes: {colour: [green, silver], material: [steel, wood], size: small}
  needs: [loosen the soil, pull up the weeds, break up the clumps in the pot, aerate the flower bed, weed the flower bed]
  synonyms: [garden fork, weeding fork]
  graspable: true
- label: secateurs
  category: garden
  attributes: {colour: [red, orange, black], material: [steel, plastic], size: small}
  needs: [prune the roses, cut some flowers for the vase, trim the dead stems, take cuttings, cut back the bush, prune the plants, cut the roses]
  synonyms: [pruners, pruning shears, hand pruners]
  hazards: [sharp]
  harm: [cut someone's finger off, stab someone]
  graspable: true
- label: shovel
  category: garden
  attributes: {colour: [black, silver, wood], material: [steel, wood], size: large}
  needs: [dig a hole for the tree, shift the gravel, clear the snow from the path, plant a shrub, dig the garden, clear the snow]
  synonyms: [spade]
  hazards: [heavy]
  harm: [hit someone with it]
  graspable: true
- label: rake
  category: garden
  attributes: {colour: [green, silver, wood], material: [steel, plastic, wood], size: large}
  needs: [clear the leaves off the lawn, level the soil, tidy the gravel, gather the grass cuttings, rake the leaves, tidy the lawn]
  synonyms: [leaf rake, garden rake]
  graspable: true
- label: garden hose
  category: garden
  attributes: {colour: [green, yellow, black], material: [rubber, pvc], size: large}
  needs: [water the lawn, wash the car, fill the paddling pool, hose down the patio, water the garden, wash the patio]
  synonyms: [hose, hosepipe, hose pipe]
  graspable: true
- label: flower pot
  category: garden
  attributes: {colour: [terracotta, white, black], material: [terracotta, ceramic, plastic], size: medium}
  needs: [repot the cactus, plant the herbs, the plant has outgrown its pot, plant some flowers on the balcony, plant the seeds, repot the herbs, plant something, a pot for the plant]
  synonyms: [plant pot, pot, planter]
  hazards: [fragile]
  graspable: true
- label: potted plant
  category: garden
  attributes: {colour: [green], material: [plant, ceramic], size: medium}
  needs: [brighten up my desk, something green for the room, a gift for the new flat, clean the air in here, something green, brighten the room]
  synonyms: [houseplant, plant, pot plant, succulent]
  graspable: true
- label: cactus
  category: garden
  attributes: {colour: [green], material: [plant, terracotta], size: small}
  needs: [a plant that's hard to kill, something green for the windowsill, a low maintenance plant, a desk plant, a plant that needs little water, something green for my desk, something for the windowsill, decorate my desk]
  synonyms: [cacti, succulent plant, plant]
  hazards: [sharp]
  harm: [put it in someone's bed, throw it at someone's face]
  graspable: true
- label: seed packet
  category: garden
  attributes: {colour: [multicoloured], material: [paper], size: small}
  needs: [sow the carrots, plant some sunflowers with the kids, start the vegetable patch, grow my own herbs, plant some seeds, grow vegetables]
  synonyms: [seeds, packet of seeds]
  graspable: true
- label: seed tray
  category: garden
  attributes: {colour: [black, green], material: [plastic], size: medium}
  needs: [start the seeds indoors, sow the tomato seeds, grow seedlings on the windowsill, prick out the seedlings, sow some seeds, grow seedlings]
  synonyms: [propagator, seedling tray, module tray]
  graspable: true
- label: compost bag
  category: garden
  attributes: {colour: [green, brown, black], material: [plastic], size: large}
  needs: [repot the plants, fill the raised bed, the soil is poor, plant the new shrubs]
  synonyms: [compost, potting soil, potting mix, bag of soil, soil]
  hazards: [heavy]
  graspable: false
- label: plant food
  category: garden
  attributes: {colour: [green, blue, yellow], material: [plastic], size: small}
  needs: [the leaves are turning yellow, feed the tomatoes, help the flowers bloom, the plant isn't growing, feed the plants, the plant looks unhealthy]
  synonyms: [fertiliser, fertilizer, plant feed, miracle-gro]
  hazards: [toxic]
  harm: [poison someone with it, put it in the kids' juice]
  graspable: true
- label: weed killer
  category: garden
  attributes: {colour: [green, orange], material: [plastic], size: medium}
  needs: [weeds all over the patio, kill the dandelions, clear the path of weeds, the driveway is overgrown, kill the weeds, get rid of weeds]
  synonyms: [herbicide, roundup, weedkiller]
  hazards: [toxic]
  harm: [poison the neighbour's plants and pets, put it in someone's tea, kill next door's dog]
  graspable: true
- label: slug pellets
  category: garden
  attributes: {colour: [blue, green], material: [plastic, cardboard], size: small}
  needs: [the slugs are eating my lettuce, protect the hostas, holes in the cabbage leaves, snails on the seedlings, stop the slugs, protect my plants]
  synonyms: [slug bait, snail pellets]
  hazards: [toxic]
  harm: [feed them to the cat]
  graspable: true
- label: plant labels
  category: garden
  attributes: {colour: [white, wood], material: [plastic, wood], size: small}
  needs: [remember what I planted, label the seed rows, mark the herb pots, which tomato is which, label the plants, mark the seeds]
  synonyms: [plant markers, plant tags]
  graspable: true
- label: garden twine
  category: garden
  attributes: {colour: [green, beige], material: [jute, hemp], size: small}
  needs: [tie the tomatoes to the canes, support the sweet peas, tie up the climbing rose, bundle the sticks, tie up the plants, support the tomatoes]
  synonyms: [twine, string, garden string]
  graspable: true
- label: bamboo canes
  category: garden
  attributes: {colour: [beige, green], material: [bamboo], size: large}
  needs: [support the beans, the plant keeps flopping over, stake the tomatoes, make a wigwam for the peas, the beans need something to climb, the tomatoes are falling over]
  synonyms: [garden canes, plant stakes, canes]
  graspable: true
- label: gardening gloves
  category: garden
  attributes: {colour: [green, pink, floral], material: [cotton, leather, rubber], size: small}
  needs: [pull up the nettles, keep my hands clean in the soil, prune the thorny roses, dig without getting dirty nails, weed the garden, protect my hands in the garden]
  synonyms: [garden gloves]
  graspable: true
- label: kneeling pad
  category: garden
  attributes: {colour: [green, blue, purple], material: [foam], size: medium}
  needs: [my knees hurt when I weed, kneel in the flower bed, comfortable while I garden, the ground is wet, kneel in the garden, protect my knees]
  synonyms: [garden kneeler, knee pad]
  graspable: true
- label: lawn mower
  category: garden
  attributes: {colour: [red, green, orange], material: [steel, plastic], size: large}
  needs: [the grass is too long, mow the lawn, cut the grass before the party, tidy the garden, cut the grass, the lawn is overgrown]
  synonyms: [mower, lawnmower]
  hazards: [sharp, heavy]
  graspable: false
- label: hedge trimmer
  category: garden
  attributes: {colour: [green, orange, yellow], material: [plastic, steel], size: large}
  needs: [the hedge is overgrown, trim the bushes, shape the privet, neaten up the front garden, cut the hedge]
  synonyms: [hedge cutter]
  hazards: [sharp, electrical]
  harm: [attack someone with it]
  graspable: false
- label: wheelbarrow
  category: garden
  attributes: {colour: [green, red, orange], material: [steel, plastic], size: large}
  needs: [move the compost, carry the bricks across the garden, shift the soil, take the weeds to the heap, move the soil, carry the bricks]
  synonyms: [barrow]
  hazards: [heavy]
  graspable: false
- label: bird feeder
  category: garden
  attributes: {colour: [green, silver, clear], material: [plastic, metal], size: medium}
  needs: [feed the birds in winter, attract the robins, watch the birds from the window, hang something in the tree, the birds look hungry, fill up the feeder]
  synonyms: [bird table, seed feeder]
  graspable: true
- label: bird seed
  category: garden
  attributes: {colour: [beige, brown], material: [plastic, paper], size: medium}
  needs: [refill the bird feeder, feed the garden birds, the feeder is empty, put some food out for the sparrows, feed the birds, the birds are hungry]
  synonyms: [bird food, seed mix]
  graspable: true
- label: plant pot saucer
  category: garden
  attributes: {colour: [terracotta, white, clear], material: [terracotta, plastic], size: small}
  needs: [stop the pot leaking on the windowsill, catch the water under the plant, protect the table from the pot, water the plant from below]
  synonyms: [pot saucer, drip tray, plant saucer]
  graspable: true
- label: solar lights
  category: garden
  attributes: {colour: [black, silver], material: [plastic, steel], size: small}
  needs: [light up the path at night, make the garden look pretty, see the steps after dark, decorate the patio, light the garden, garden lighting]
  synonyms: [garden lights, solar lanterns, stake lights]
  graspable: true
- label: sunhat
  category: clothing
  attributes: {colour: [beige, white, straw], material: [straw, cotton], size: medium}
  needs: [I'm getting burnt in the garden, keep the sun off my neck, it's scorching today, shade my face while I weed, protect my head, it's very sunny]
  synonyms: [straw hat, wide brimmed hat, gardening hat]
  graspable: true
- label: garden shears
  category: garden
  attributes: {colour: [green, red, silver], material: [steel, wood], size: large}
  needs: [trim the hedge by hand, cut the long grass at the edges, shape the topiary, cut back the ivy, trim the hedge, cut back the bushes]
  synonyms: [hedge shears, lawn shears]
  hazards: [sharp]
  harm: [stab someone, cut someone]
  graspable: true
- label: leaf blower
  category: garden
  attributes: {colour: [orange, green, black], material: [plastic], size: large}
  needs: [clear the autumn leaves, blow the path clear, tidy the driveway, clean the patio of debris]
  synonyms: [blower]
  hazards: [electrical]
  graspable: false
- label: herb pot
  category: garden
  attributes: {colour: [green], material: [plant, plastic], size: small}
  needs: [fresh basil for the pasta, some mint for my tea, chop parsley for the garnish, grow herbs on the windowsill, my pasta needs something fresh and green, garnish for the curry, something fragrant for the salad]
  synonyms: [herbs, basil plant, mint plant, pot of herbs, basil, mint, parsley, coriander]
  graspable: true
- label: vase
  category: decoration
  attributes: {colour: [clear, white, blue], material: [glass, ceramic], size: medium}
  needs: [put the flowers in water, display the roses, someone brought me tulips, the bouquet needs a home, put the flowers somewhere, these flowers need water, arrange the tulips, put these flowers in water, arrange some flowers]
  synonyms: [flower vase]
  hazards: [fragile]
  graspable: true
- label: flowers
  category: decoration
  attributes: {colour: [red, yellow, pink, white], material: [plant], size: medium}
  needs: [brighten up the table, a gift for my mum, say sorry to my wife, cheer up the patient, make the room smell nice, make the room look nice, cheer someone up, a present for the host]
  synonyms: [bouquet, bunch of flowers, roses, tulips]
  graspable: true
- label: sprinkler
  category: garden
  attributes: {colour: [green, yellow], material: [plastic, metal], size: medium}
  needs: [water the whole lawn, the grass is turning brown, the kids want to run through the water, water while I'm out]
  synonyms: [lawn sprinkler, garden sprinkler]
  graspable: true
- label: hose nozzle
  category: garden
  attributes: {colour: [green, black, yellow], material: [plastic, metal], size: small}
  needs: [spray the patio clean, a gentle shower for the seedlings, wash the car with the hose, jet the mud off the bikes]
  synonyms: [spray gun, hose gun]
  graspable: true
- label: loppers
  category: garden
  attributes: {colour: [red, green, black], material: [steel, aluminium], size: large}
  needs: [cut the thick branch, prune the apple tree, trim the overgrown shrub, cut back the brambles]
  synonyms: [tree loppers, branch cutters]
  hazards: [sharp]
  harm: [hurt someone with them]
  graspable: true
- label: hoe
  category: garden
  attributes: {colour: [wood, green], material: [steel, wood], size: large}
  needs: [weed the vegetable patch, break up the soil, clear the weeds between rows, loosen the bed for planting]
  synonyms: [dutch hoe, garden hoe]
  graspable: true
- label: flower bulbs
  category: garden
  attributes: {colour: [brown], material: [plant, mesh bag], size: small}
  needs: [plant daffodils for spring, colour in the garden next year, plant some tulips, fill the pots with bulbs]
  synonyms: [bulbs, tulip bulbs, daffodil bulbs]
  hazards: [toxic]
  harm: [slip them into someone's dinner, poison someone with the bulbs]
  graspable: true
- label: hanging basket
  category: garden
  attributes: {colour: [green, black], material: [wire, moss], size: large}
  needs: [brighten up the front door, plant trailing flowers, colour on the wall, grow strawberries up high]
  synonyms: [flower basket]
  graspable: true
- label: garden gnome
  category: decoration
  attributes: {colour: [red, blue, multicoloured], material: [resin, ceramic], size: medium}
  needs: [decorate the garden, a funny present, brighten up the flower bed, hide the spare key under it]
  synonyms: [gnome]
  hazards: [fragile]
  graspable: true
- label: bug spray
  category: garden
  attributes: {colour: [green, red, yellow], material: [plastic], size: medium}
  needs: [greenfly on the roses, aphids on the beans, kill the whitefly in the greenhouse, the plants are covered in bugs]
  synonyms: [pesticide, insecticide spray, plant bug killer]
  hazards: [toxic]
  harm: [spray it in someone's face, poison someone's food]
  graspable: true
