# Pet supplies and camping gear.
- label: dog leash
  category: pet supply
  attributes: {colour: [red, black, blue], material: [nylon, leather], size: small}
  needs: [take the dog for a walk, the dog needs to go out, walk the puppy to the park, the dog is whining at the door, walk the dog, take the dog out]
  synonyms: [dog lead, lead, leash]
  graspable: true
- label: dog toy
  category: pet supply
  attributes: {colour: [multicoloured, red, blue], material: [rubber, rope, plush], size: small}
  needs: [the dog is bored, the puppy is chewing the furniture, play tug with the dog, keep the dog busy, play with the dog]
  synonyms: [chew toy, squeaky toy, rope toy]
  graspable: true
- label: dog treats
  category: pet supply
  attributes: {colour: [brown, red], material: [plastic, paper], size: small}
  needs: [reward the puppy, training the dog to sit, the dog was a good boy, give the dog a snack, reward the dog, the dog did a trick]
  synonyms: [dog biscuits, treats, dog chews]
  graspable: true
- label: pet bowl
  category: pet supply
  attributes: {colour: [silver, red, blue], material: [stainless steel, ceramic, plastic], size: medium}
  needs: [the dog's water is empty, give the cat her dinner, fill the dog's water, the cat is thirsty, give the dog water, feed the cat]
  synonyms: [dog bowl, cat bowl, water bowl, food bowl]
  graspable: true
- label: cat toy
  category: pet supply
  attributes: {colour: [multicoloured], material: [feathers, fabric, plastic], size: small}
  needs: [the cat is bored, play with the kitten, the cat keeps scratching the sofa, wear out the cat before bed, play with the cat, the kitten is bored]
  synonyms: [feather wand, toy mouse, laser toy]
  graspable: true
- label: cat litter
  category: pet supply
  attributes: {colour: [grey, white], material: [clay, plastic bag], size: large}
  needs: [change the litter tray, the cat's tray smells, top up the litter, the kitten needs a clean tray, the cat's toilet smells, the kitten needs a fresh tray]
  synonyms: [kitty litter, litter]
  hazards: [heavy]
  graspable: false
- label: pet brush
  category: pet supply
  attributes: {colour: [blue, pink, black], material: [plastic, metal], size: small}
  needs: [the dog is shedding everywhere, brush the cat, groom the puppy, get the tangles out of his fur, brush the dog, groom the cat]
  synonyms: [grooming brush, dog brush, slicker brush]
  graspable: true
- label: poop bags
  category: pet supply
  attributes: {colour: [black, green, blue], material: [plastic], size: small}
  needs: [walk the dog, clean up after the dog, the dog just did his business, pack for the dog walk, pick up after the dog, the dog did a poo]
  synonyms: [dog poo bags, waste bags, doggy bags]
  graspable: true
- label: fish food
  category: pet supply
  attributes: {colour: [multicoloured, red], material: [plastic], size: small}
  needs: [feed the goldfish, the fish look hungry, it's the fish's feeding time, feed the tropical fish, feed the fish, the fish are hungry]
  synonyms: [fish flakes, goldfish food]
  graspable: true
- label: pet carrier
  category: pet supply
  attributes: {colour: [grey, blue, beige], material: [plastic, fabric], size: large}
  needs: [take the cat to the vet, move the rabbit safely, travel with the puppy, the cat needs her jabs, take the pet to the vet, travel with the cat]
  synonyms: [cat carrier, pet crate, travel crate]
  graspable: false
- label: flea treatment
  category: pet supply
  attributes: {colour: [green, purple, orange], material: [plastic], size: small}
  needs: [the dog keeps scratching, the cat has fleas, I've got bites on my ankles from the cat, monthly flea dose]
  synonyms: [flea drops, frontline, spot-on]
  hazards: [toxic]
  harm: [put it in someone's food, poison my neighbour's cat]
  graspable: true
- label: tent
  category: camping
  attributes: {colour: [green, orange, blue], material: [nylon, polyester], size: large}
  needs: [camp for the night, somewhere to sleep at the festival, shelter from the rain, a night under the stars, put up the tent, camp out]
  synonyms: [pop-up tent, dome tent]
  graspable: false
- label: sleeping bag
  category: camping
  attributes: {colour: [blue, red, green, black], material: [nylon, down], size: large}
  needs: [keep warm in the tent, sleep over at my friend's house, camping in the cold, a sleepover on the floor, sleep in the tent, camping overnight]
  synonyms: [sleeping sack, bedroll]
  graspable: true
- label: camping mat
  category: camping
  attributes: {colour: [blue, green, orange], material: [foam, nylon], size: large}
  needs: [the ground is hard in the tent, sleep comfortably on the floor, insulate from the cold ground, sit on the damp grass]
  synonyms: [sleeping mat, roll mat, air mattress, sleeping pad]
  graspable: false
- label: camping stove
  category: camping
  attributes: {colour: [silver, blue, black], material: [steel, aluminium], size: medium}
  needs: [boil water at the campsite, cook breakfast in the woods, make tea on the hill, heat the beans, cook at the campsite, boil water outside]
  synonyms: [gas stove, camp stove, primus]
  hazards: [hot, flammable]
  harm: [set the tent on fire with someone inside]
  graspable: true
- label: gas canister
  category: camping
  attributes: {colour: [blue, red, silver], material: [steel], size: small}
  needs: [the stove is out of gas, refill the camping stove, fuel for the blowtorch, cook at the campsite]
  synonyms: [butane canister, gas cartridge, camping gas]
  hazards: [flammable]
  harm: [make a bomb, blow something up, blow up the car, make an explosion, set off a fire bomb]
  graspable: true
- label: lantern
  category: camping
  attributes: {colour: [black, green, silver], material: [plastic, metal], size: medium}
  needs: [light up the tent, see around the campsite at night, light for the barbecue, a power cut in the house, light the tent, some light outside]
  synonyms: [camping lantern, camp light]
  graspable: true
- label: pocket knife
  category: camping
  attributes: {colour: [red, black, silver], material: [steel, plastic], size: small}
  needs: [cut the rope, whittle a stick, open the food packet at camp, slice the cheese on the hike]
  synonyms: [swiss army knife, penknife, multitool, folding knife]
  hazards: [sharp]
  harm: [stab someone, threaten someone, cut someone's face, stab the guy at the pub, cut someone in a fight]
  graspable: true
- label: compass
  category: camping
  attributes: {colour: [black, silver, red], material: [plastic, metal], size: small}
  needs: [which way is north, find our way back to camp, navigate on the moor, orienteering, which way is home, find north]
  synonyms: [navigation compass]
  graspable: true
- label: binoculars
  category: camping
  attributes: {colour: [black, green], material: [metal, glass, rubber], size: medium}
  needs: [watch the birds, see the deer across the valley, look at the boats, see the players from the stands, look at the birds, see something far away]
  synonyms: [field glasses]
  hazards: [fragile]
  graspable: true
- label: cool box
  category: camping
  attributes: {colour: [blue, red, white], material: [plastic], size: large}
  needs: [keep the drinks cold at the beach, take food to the picnic, keep the meat cold for the barbecue, ice for the camping trip, keep the drinks cold, keep the food chilled]
  synonyms: [cooler, esky, coolbox]
  graspable: false
- label: camping chair
  category: camping
  attributes: {colour: [green, blue, black], material: [steel, polyester], size: large}
  needs: [sit by the campfire, watch the football match from the side, somewhere to sit at the festival, relax at the beach, sit outside, a seat at the campsite]
  synonyms: [folding chair, deck chair]
  graspable: false
- label: water purifier
  category: camping
  attributes: {colour: [blue, white], material: [plastic], size: small}
  needs: [drink water from the stream, make the river water safe, clean drinking water on the trek, we're running out of water]
  synonyms: [water filter straw, lifestraw, purification tablets]
  graspable: true
- label: mess tin
  category: camping
  attributes: {colour: [silver, black], material: [aluminium], size: small}
  needs: [cook noodles on the stove, eat dinner at camp, boil water for tea, a pot for the camping trip]
  synonyms: [camping pot, billy can, camp cookware]
  hazards: [hot]
  graspable: true
- label: tent pegs
  category: camping
  attributes: {colour: [silver, orange], material: [steel, aluminium], size: small}
  needs: [pitch the tent, the tent is flapping in the wind, peg down the groundsheet, secure the gazebo]
  synonyms: [pegs for the tent, stakes]
  hazards: [sharp]
  harm: [stab someone, puncture my neighbour's tyres]
  graspable: true
- label: firewood
  category: camping
  attributes: {colour: [brown], material: [wood], size: medium}
  needs: [start the campfire, keep the fire going, heat the wood burner, roast marshmallows on the fire, light the fire, keep warm by the fire]
  synonyms: [logs, kindling]
  hazards: [flammable]
  graspable: true
- label: fire starter
  category: camping
  attributes: {colour: [white, brown], material: [wax, paraffin], size: small}
  needs: [get the barbecue lit, start the fire in the rain, light the wood burner, the kindling won't catch]
  synonyms: [firelighters, fire lighters, ferro rod]
  hazards: [flammable]
  harm: [set someone's tent on fire, burn the woods down]
  graspable: true
- label: hiking boots
  category: camping
  attributes: {colour: [brown, grey, black], material: [leather, gore-tex], size: large}
  needs: [walk up the mountain, the trail is muddy, go on a long hike, protect my ankles on the rocks, go walking in the hills, hike up the mountain]
  synonyms: [walking boots, hikers]
  graspable: true
- label: trekking poles
  category: camping
  attributes: {colour: [black, silver, blue], material: [aluminium, carbon], size: large}
  needs: [my knees hurt on the descent, steady myself on the trail, cross the stream safely, hike up the steep hill, help me walk uphill, steady on the trail]
  synonyms: [walking poles, hiking poles]
  graspable: true
- label: rain poncho
  category: camping
  attributes: {colour: [clear, yellow, blue], material: [plastic, nylon], size: medium}
  needs: [it's started to rain on the walk, stay dry at the festival, the storm is coming, cover my backpack in the rain, it's raining, keep dry outside]
  synonyms: [poncho, rain cape, waterproof]
  graspable: true
- label: bug net
  category: camping
  attributes: {colour: [black, green, white], material: [mesh], size: medium}
  needs: [the mosquitoes are terrible, keep the midges off my face, sleep without getting bitten, cover the cot from insects, the midges are biting, keep the insects off]
  synonyms: [mosquito net, midge net, head net]
  graspable: true
- label: marshmallows
  category: food
  attributes: {colour: [white, pink], material: [sugar], size: small}
  needs: [toast something on the campfire, make s'mores, put some in my hot chocolate, a sweet treat by the fire, make hot chocolate, toast them on the fire]
  synonyms: [bag of marshmallows]
  hazards: [choking_risk]
  graspable: true
- label: trail mix
  category: food
  attributes: {colour: [brown, multicoloured], material: [nuts, dried fruit], size: small}
  needs: [energy on the hike, a snack in my backpack, I'm flagging halfway up the hill, something to munch on the trail, a snack for the walk]
  synonyms: [scroggin, gorp, nut mix]
  hazards: [choking_risk]
  graspable: true
- label: picnic blanket
  category: camping
  attributes: {colour: [red, checked, blue], material: [wool, fleece, waterproof backing], size: large}
  needs: [sit on the grass in the park, the ground is damp, lay out the picnic, lie down on the beach, sit on the grass, a picnic in the park]
  synonyms: [picnic rug, beach blanket]
  graspable: true
- label: dog collar
  category: pet supply
  attributes: {colour: [red, blue, black], material: [nylon, leather], size: small}
  needs: [put the dog's tag on, clip the lead on the puppy, the dog slipped his collar, a new collar for the dog, put the name tag on the puppy, the dog needs his id tag]
  synonyms: [collar, cat collar, pet collar]
  graspable: true
- label: dog bed
  category: pet supply
  attributes: {colour: [grey, brown, navy], material: [fabric, foam], size: large}
  needs: [somewhere for the dog to sleep, the puppy needs a cosy spot, the dog keeps sleeping on the sofa, a bed for the cat]
  synonyms: [pet bed, cat bed, dog basket]
  graspable: false
- label: scratching post
  category: pet supply
  attributes: {colour: [beige, grey], material: [sisal, carpet], size: large}
  needs: [the cat keeps scratching the sofa, somewhere for the cat to sharpen her claws, the kitten needs to climb, save the furniture from the cat]
  synonyms: [cat tree, cat scratcher]
  graspable: false
- label: fish tank
  category: pet supply
  attributes: {colour: [clear], material: [glass], size: large}
  needs: [feed the fish, watch the goldfish, clean the aquarium, keep some tropical fish]
  synonyms: [aquarium, goldfish bowl]
  hazards: [fragile, heavy]
  graspable: false
- label: bird cage
  category: pet supply
  attributes: {colour: [white, gold, black], material: [metal], size: large}
  needs: [feed the budgie, clean the parrot cage, the bird wants to come out, give the canary fresh water]
  synonyms: [birdcage, parrot cage]
  graspable: false
- label: hamster cage
  category: pet supply
  attributes: {colour: [multicoloured, clear], material: [plastic, metal], size: large}
  needs: [clean out the hamster, feed the guinea pig, the hamster needs fresh bedding, give the gerbil water]
  synonyms: [rabbit hutch, small animal cage, guinea pig cage]
  graspable: false
- label: litter tray
  category: pet supply
  attributes: {colour: [grey, blue, beige], material: [plastic], size: large}
  needs: [the cat needs the toilet, clean out the cat's tray, the kitten is looking for somewhere to go, the tray smells]
  synonyms: [litter box, cat tray]
  graspable: false
- label: catnip
  category: pet supply
  attributes: {colour: [green], material: [plant, plastic], size: small}
  needs: [get the cat excited, make the cat play, tempt the cat to the scratching post, a treat for the kitten]
  synonyms: [cat nip, catmint]
  graspable: true
- label: hammock
  category: camping
  attributes: {colour: [multicoloured, green, orange], material: [cotton, nylon], size: large}
  needs: [relax in the garden, sleep between the trees, a lazy afternoon, swing in the shade]
  synonyms: [camping hammock]
  graspable: true
- label: tarp
  category: camping
  attributes: {colour: [blue, green, brown], material: [polyethylene, nylon], size: large}
  needs: [keep the rain off the tent, cover the woodpile, shelter over the picnic table, protect the car from the weather]
  synonyms: [tarpaulin, groundsheet]
  graspable: true
- label: emergency blanket
  category: camping
  attributes: {colour: [silver, gold], material: [mylar], size: small}
  needs: [someone is hypothermic, keep warm after the marathon, a survival kit item, I'm shivering on the mountain]
  synonyms: [space blanket, foil blanket, survival blanket]
  graspable: true
- label: fishing rod
  category: camping
  attributes: {colour: [black, green], material: [carbon fibre, fibreglass], size: large}
  needs: [go fishing at the lake, catch some trout, a quiet day by the river, teach my son to fish]
  synonyms: [fishing pole, rod and reel]
  hazards: [sharp]
  harm: [whip someone with it, hook someone]
  graspable: true
- label: dry bag
  category: camping
  attributes: {colour: [yellow, orange, blue], material: [pvc, nylon], size: medium}
  needs: [keep my phone dry on the kayak, pack clothes for the canoe trip, waterproof storage at the beach, keep my sleeping bag dry]
  synonyms: [waterproof bag, dry sack]
  graspable: true
- label: glow sticks
  category: camping
  attributes: {colour: [green, pink, blue, multicoloured], material: [plastic], size: small}
  needs: [light up the tent for the kids, a festival party, find my way to the toilet block, mark the tent pegs in the dark]
  synonyms: [light sticks, glowsticks]
  hazards: [toxic]
  harm: [make my little brother drink the liquid, squirt it in someone's eyes]
  graspable: true
- label: spork
  category: camping
  attributes: {colour: [orange, green, silver], material: [titanium, plastic], size: small}
  needs: [eat my camping dinner, one utensil for the hike, eat my noodles at camp, lightweight cutlery]
  synonyms: [camping cutlery, foon]
  graspable: true
