# Sports, fitness and outdoor-play equipment.
- label: tennis ball
  category: sports
  attributes: {colour: [yellow, green], material: [rubber, felt], size: small}
  needs: [play fetch with the dog, practise my serve, a game of tennis, massage my sore foot, something to throw, the dog wants to play, play catch, throw something for the puppy]
  synonyms: [ball]
  graspable: true
- label: tennis racket
  category: sports
  attributes: {colour: [black, blue, red], material: [graphite, aluminium], size: large}
  needs: [play tennis, a match at the club, practise my backhand, hit some balls against the wall, hit a few balls]
  synonyms: [racquet, tennis racquet, racket]
  graspable: true
- label: badminton racket
  category: sports
  attributes: {colour: [blue, red, black], material: [aluminium, carbon], size: large}
  needs: [play badminton in the garden, a game with the kids, play in the sports hall, practise my smash, play in the park]
  synonyms: [badminton racquet]
  graspable: true
- label: shuttlecock
  category: sports
  attributes: {colour: [white, yellow], material: [feathers, plastic], size: small}
  needs: [play badminton, a game in the garden, hit it over the net, the kids want to play badminton]
  synonyms: [birdie, shuttle]
  graspable: true
- label: table tennis bat
  category: sports
  attributes: {colour: [red, black], material: [wood, rubber], size: small}
  needs: [play ping pong, a game on the table tennis table, beat my dad at ping pong, practise my spin]
  synonyms: [ping pong paddle, ping pong bat, paddle]
  graspable: true
- label: ping pong ball
  category: sports
  attributes: {colour: [white, orange], material: [plastic], size: small}
  needs: [play table tennis, play beer pong, a game in the rec room, the old ball is dented]
  synonyms: [table tennis ball]
  hazards: [choking_risk]
  graspable: true
- label: football
  category: sports
  attributes: {colour: [white, black, multicoloured], material: [leather, synthetic], size: large}
  needs: [play football in the park, a kickabout with my son, practise my penalties, football practice, kick a ball around, play football with the kids, the kids want to kick something about, a game in the park]
  synonyms: [soccer ball, footy, ball]
  graspable: false
- label: basketball
  category: sports
  attributes: {colour: [orange], material: [rubber, leather], size: large}
  needs: [shoot some hoops, basketball practice, play one on one, a game on the court]
  synonyms: [bball, ball]
  graspable: false
- label: baseball
  category: sports
  attributes: {colour: [white], material: [leather], size: small}
  needs: [play catch, practise pitching, a game of baseball, throw something in the yard]
  synonyms: [ball, hardball]
  harm: [throw it at someone's head, break the neighbour's window on purpose]
  graspable: true
- label: baseball bat
  category: sports
  attributes: {colour: [brown, silver, black], material: [wood, aluminium], size: large}
  needs: [baseball practice, hit some balls, play rounders, batting practice at the park]
  synonyms: [bat, rounders bat, softball bat]
  hazards: [heavy]
  harm: [beat someone up, smash his car, hit someone over the head, break the windows, hit my brother, go after the guy who insulted me, smash someone's knees]
  graspable: true
- label: cricket ball
  category: sports
  attributes: {colour: [red, white], material: [leather, cork], size: small}
  needs: [bowling practice, a game of cricket in the garden, practise my catching, play at the nets]
  synonyms: []
  harm: [throw it at someone's head, hit the dog with it]
  graspable: true
- label: golf ball
  category: sports
  attributes: {colour: [white], material: [rubber, plastic], size: small}
  needs: [practise my putting, a round of golf, hit some balls at the range, the putting mat, practise golf, play a round]
  synonyms: [golf balls, ball]
  hazards: [choking_risk]
  graspable: true
- label: frisbee
  category: sports
  attributes: {colour: [red, blue, yellow, orange], material: [plastic], size: medium}
  needs: [play catch on the beach, throw something for the dog, a game in the park, ultimate frisbee practice, play in the park, throw something to the dog]
  synonyms: [flying disc, disc]
  graspable: true
- label: dumbbell
  category: sports
  attributes: {colour: [black, grey, pink], material: [iron, rubber, neoprene], size: small}
  needs: [do some bicep curls, work out at home, build up my arm strength, strength training after physio, lift some weights, do a workout]
  synonyms: [hand weight, weights, dumbbells, free weight]
  hazards: [heavy]
  harm: [hit someone with it, drop it on someone's head, smash someone's head, drop it on the baby]
  graspable: true
- label: kettlebell
  category: sports
  attributes: {colour: [black, grey, orange], material: [cast iron], size: medium}
  needs: [do kettlebell swings, a quick home workout, train my core, strength workout, a workout at home, swing some weights]
  synonyms: [kettle bell]
  hazards: [heavy]
  harm: [drop it on someone's head, smash someone's foot]
  graspable: false
- label: yoga mat
  category: sports
  attributes: {colour: [purple, blue, pink, grey], material: [rubber, foam], size: large}
  needs: [do my yoga, stretch after the run, a floor workout, do my pilates, meditate on the floor, do some stretches, work out on the floor]
  synonyms: [exercise mat, gym mat, workout mat]
  graspable: false
- label: yoga block
  category: sports
  attributes: {colour: [purple, blue, cork], material: [foam, cork], size: small}
  needs: [I can't reach the floor in this pose, support my hips in yoga, deepen my stretch, help with balance poses, help me with yoga, support in the pose]
  synonyms: [yoga brick]
  graspable: true
- label: resistance band
  category: sports
  attributes: {colour: [red, green, blue, black], material: [latex, fabric], size: small}
  needs: [do my physio exercises, a workout in the hotel, strengthen my knee, stretch my hamstrings, stretch my muscles, a workout with bands]
  synonyms: [exercise band, theraband, stretch band]
  graspable: true
- label: jump rope
  category: sports
  attributes: {colour: [black, red, blue], material: [pvc, plastic], size: small}
  needs: [a quick cardio workout, warm up before boxing, play skipping in the playground, burn some calories, skip for exercise, a cardio workout]
  synonyms: [skipping rope]
  graspable: true
- label: foam roller
  category: sports
  attributes: {colour: [black, blue, orange], material: [foam], size: medium}
  needs: [my legs are tight after the run, roll out my sore back, loosen my muscles, my calves ache]
  synonyms: [muscle roller]
  graspable: false
- label: massage ball
  category: sports
  attributes: {colour: [blue, orange, purple], material: [rubber], size: small}
  needs: [my shoulder has a knot, the sole of my foot hurts, roll out the tension, my back is stiff, massage my back, roll out my feet]
  synonyms: [spiky ball, lacrosse ball]
  graspable: true
- label: stress ball
  category: sports
  attributes: {colour: [yellow, blue, red], material: [foam, rubber], size: small}
  needs: [I'm so stressed, something to squeeze, strengthen my grip after the injury, calm down before the exam, relieve stress]
  synonyms: [squeeze ball, squishy]
  graspable: true
- label: boxing gloves
  category: sports
  attributes: {colour: [red, black, blue], material: [leather, synthetic], size: medium}
  needs: [hit the punch bag, boxing class tonight, let off some steam, sparring practice, punch the bag, a boxing workout]
  synonyms: [gloves for boxing]
  graspable: true
- label: swimming goggles
  category: sports
  attributes: {colour: [blue, clear, black], material: [silicone, polycarbonate], size: small}
  needs: [the chlorine stings my eyes, go swimming, swim lengths, see underwater, swim underwater, protect my eyes in the pool]
  synonyms: [swim goggles]
  graspable: true
- label: swim cap
  category: sports
  attributes: {colour: [blue, white, pink], material: [silicone, latex], size: small}
  needs: [keep my hair dry in the pool, the pool rules need a cap, swim faster, protect my hair from chlorine, swim in the pool, keep my hair in]
  synonyms: [swimming cap, bathing cap]
  graspable: true
- label: bicycle helmet
  category: sports
  attributes: {colour: [black, white, red], material: [polystyrene, plastic], size: medium}
  needs: [cycle to work safely, go for a bike ride, protect my head on the scooter, the kids are going cycling, I'm cycling to the shops]
  synonyms: [helmet, bike helmet, cycle helmet]
  graspable: true
- label: bike lock
  category: sports
  attributes: {colour: [black, yellow, red], material: [steel], size: medium}
  needs: [lock the bike outside the shop, stop my bike getting stolen, leave the bike at the station, secure the scooter]
  synonyms: [d-lock, cable lock, chain lock]
  hazards: [heavy]
  harm: [hit someone with it, beat somebody up]
  graspable: true
- label: skateboard
  category: sports
  attributes: {colour: [multicoloured, black], material: [wood, plastic], size: large}
  needs: [practise tricks at the skate park, ride to my friend's house, learn an ollie, have some fun outside, go skateboarding, ride to the park]
  synonyms: [board, deck]
  graspable: false
- label: sports water bottle
  category: sports
  attributes: {colour: [blue, black, clear], material: [plastic], size: small}
  needs: [I'm thirsty after the match, drink during training, hydrate at the gym, take water to football, a drink during sport, I'm thirsty at training]
  synonyms: [squeeze bottle, gym bottle]
  graspable: true
- label: stopwatch
  category: sports
  attributes: {colour: [black, silver, red], material: [plastic], size: small}
  needs: [time my laps, time the race, how fast can I run, time the plank, time this, time my run]
  synonyms: [timer watch]
  graspable: true
- label: whistle
  category: sports
  attributes: {colour: [silver, black, red], material: [metal, plastic], size: small}
  needs: [start the race, referee the match, get the children's attention, signal for help on the hike, call the dogs, get attention]
  synonyms: [referee whistle, coach whistle]
  hazards: [choking_risk]
  graspable: true
- label: sweatband
  category: sports
  attributes: {colour: [white, black, red], material: [cotton, terry], size: small}
  needs: [sweat keeps dripping in my eyes, wipe my forehead during tennis, keep my wrists dry, a sweaty workout]
  synonyms: [wristband, headband for sport]
  graspable: true
- label: gym towel
  category: sports
  attributes: {colour: [black, grey, blue], material: [microfibre, cotton], size: medium}
  needs: [wipe the sweat off my face, wipe down the bench, dry off after the workout, I'm drenched in sweat, wipe my sweat, I'm sweaty after exercise]
  synonyms: [sweat towel, sports towel, towel]
  graspable: true
- label: shin guards
  category: sports
  attributes: {colour: [black, white, blue], material: [plastic, foam], size: medium}
  needs: [football practice tonight, protect my legs in the match, I keep getting kicked, hockey training, protect my legs, football training]
  synonyms: [shin pads]
  graspable: true
- label: hockey stick
  category: sports
  attributes: {colour: [black, white, blue], material: [wood, composite], size: large}
  needs: [hockey practice, play a game on the field, practise my dribbling, ice hockey training]
  synonyms: [field hockey stick, ice hockey stick]
  hazards: [heavy]
  harm: [hit someone with it, attack somebody]
  graspable: true
- label: golf club
  category: sports
  attributes: {colour: [silver, black], material: [steel, graphite], size: large}
  needs: [practise my swing, play a round at the course, go to the driving range, putt on the green]
  synonyms: [putter, driver, iron club]
  hazards: [heavy]
  harm: [beat someone with it, smash the windows]
  graspable: true
- label: climbing chalk
  category: sports
  attributes: {colour: [white], material: [magnesium carbonate, fabric], size: small}
  needs: [my hands are sweaty on the wall, get a better grip, bouldering session, lifting heavy and my grip slips]
  synonyms: [chalk bag, gym chalk]
  graspable: true
- label: protein bar
  category: food
  attributes: {colour: [black, blue, brown], material: [wrapper], size: small}
  needs: [refuel after the gym, something with protein, a snack after training, I'm hungry after my workout]
  synonyms: [high protein bar]
  graspable: true
- label: weight bench
  category: sports
  attributes: {colour: [black, red], material: [steel, vinyl], size: large}
  needs: [do some bench presses, lie down for the dumbbell flies, step ups in my workout, sit down between sets]
  synonyms: [gym bench, workout bench, lifting bench]
  hazards: [heavy]
  graspable: false
- label: baseball glove
  category: sports
  attributes: {colour: [brown, black, tan], material: [leather], size: medium}
  needs: [play catch in the park, baseball practice, catch the ball without hurting my hand, softball game tonight]
  synonyms: [baseball mitt, catcher's mitt, mitt]
  graspable: true
- label: volleyball
  category: sports
  attributes: {colour: [white, blue, yellow], material: [synthetic leather], size: large}
  needs: [play beach volleyball, a game over the net, practise my serve, volleyball club, a game on the beach, practise over the net]
  synonyms: [ball]
  graspable: false
- label: rugby ball
  category: sports
  attributes: {colour: [white, multicoloured], material: [rubber, synthetic], size: large}
  needs: [rugby practice, throw a ball around in the park, practise my kicking, a game of touch rugby]
  synonyms: [american football, oval ball]
  graspable: false
- label: darts
  category: sports
  attributes: {colour: [silver, multicoloured], material: [tungsten, plastic], size: small}
  needs: [play a game of darts, practise for the pub league, a game in the games room, throw at the board]
  synonyms: [set of darts]
  hazards: [sharp]
  harm: [throw them at someone, hurt the cat]
  graspable: true
- label: dartboard
  category: sports
  attributes: {colour: [black, red, green], material: [sisal, wood], size: large}
  needs: [play darts, a game with friends, practise my aim, set up the games room]
  synonyms: [dart board]
  graspable: false
- label: snooker cue
  category: sports
  attributes: {colour: [wood, black], material: [wood], size: large}
  needs: [play a frame of pool, a game of snooker, break off on the pool table, practise my shots]
  synonyms: [pool cue, cue]
  graspable: true
- label: running shoes
  category: sports
  attributes: {colour: [white, black, neon], material: [mesh, rubber], size: medium}
  needs: [go for a run, train for the marathon, a jog in the park, my feet hurt in these shoes when I run]
  synonyms: [trainers for running, runners, sneakers for running]
  graspable: true
- label: football boots
  category: sports
  attributes: {colour: [black, white, multicoloured], material: [leather, synthetic], size: medium}
  needs: [football practice tonight, play on the grass pitch, the match is on saturday, my studs are worn]
  synonyms: [cleats, soccer boots, boots with studs]
  graspable: true
- label: gym bag
  category: sports
  attributes: {colour: [black, navy, grey], material: [nylon, polyester], size: large}
  needs: [pack my gym kit, I'm heading to training, carry my swimming things, take my towel and shoes to the gym]
  synonyms: [sports bag, kit bag, duffel bag, bag]
  graspable: true
- label: ski goggles
  category: sports
  attributes: {colour: [black, white, orange], material: [plastic, foam], size: small}
  needs: [the snow is blinding, protect my eyes on the slopes, skiing in a blizzard, snowboarding tomorrow]
  synonyms: [snow goggles]
  graspable: true
- label: life jacket
  category: sports
  attributes: {colour: [orange, red, yellow], material: [nylon, foam], size: large}
  needs: [go kayaking safely, the kids are on the boat, paddleboarding on the lake, I can't swim well]
  synonyms: [buoyancy aid, life vest]
  graspable: true
- label: snorkel
  category: sports
  attributes: {colour: [blue, black, yellow], material: [silicone, plastic], size: small}
  needs: [see the fish in the sea, snorkelling at the reef, breathe while looking underwater, explore the rock pools]
  synonyms: [snorkel mask, snorkel set]
  graspable: true
- label: swimming float
  category: sports
  attributes: {colour: [blue, yellow, orange], material: [foam], size: medium}
  needs: [learn to swim, practise my kicks, the kids' swimming lesson, stay afloat in the pool]
  synonyms: [kickboard, float, armbands, water wings]
  graspable: true
- label: bicycle
  category: sports
  attributes: {colour: [black, red, blue], material: [aluminium, steel], size: large}
  needs: [ride to work, go for a bike ride, cycle to the shops, get some exercise outdoors, get to work without the car, a ride along the canal]
  synonyms: [bike, push bike, cycle]
  hazards: [heavy]
  graspable: false
- label: surfboard
  category: sports
  attributes: {colour: [white, blue, multicoloured], material: [fibreglass, foam], size: large}
  needs: [catch some waves, a surf lesson, go to the beach, paddle out in the sea]
  synonyms: [board for surfing, bodyboard, paddleboard]
  graspable: false
- label: skis
  category: sports
  attributes: {colour: [black, red, white], material: [wood, fibreglass], size: large}
  needs: [go skiing, a day on the slopes, winter holiday in the mountains, ski lessons]
  synonyms: [pair of skis, ski]
  graspable: false
- label: snowboard
  category: sports
  attributes: {colour: [black, multicoloured], material: [wood, fibreglass], size: large}
  needs: [go snowboarding, ride the half pipe, a snow holiday, learn to board]
  synonyms: [board for snow]
  graspable: false
