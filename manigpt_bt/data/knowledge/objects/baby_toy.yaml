# Baby care and toys: nursery things, soft toys, games for children.
- label: baby bottle
  category: baby care
  attributes: {colour: [clear, blue, pink], material: [plastic, glass, silicone], size: small}
  needs: [the baby is hungry, it's time for the baby's feed, the baby is crying for milk, warm some milk for the little one, the night feed, feed the baby, the baby is fussing for a feed, give the baby some water, time for his milk]
  synonyms: [feeding bottle, bottle, baby's bottle]
  graspable: true
- label: pacifier
  category: baby care
  attributes: {colour: [blue, pink, clear, green], material: [silicone, plastic], size: small}
  needs: [the baby won't stop crying, settle the baby to sleep, calm her down, the baby is fussy, soothe him in the pram, the baby is teething and crying, the baby keeps waking, quiet the baby on the train]
  synonyms: [dummy, soother, binky, paci]
  hazards: [choking_risk]
  graspable: true
- label: teething ring
  category: baby care
  attributes: {colour: [blue, green, orange, pink], material: [silicone, rubber], size: small}
  needs: [the baby is teething, her gums are sore, he keeps chewing everything, soothe the baby's new tooth, the baby is chewing everything, the baby's gums hurt]
  synonyms: [teether, teething toy]
  graspable: true
- label: bib
  category: baby care
  attributes: {colour: [white, blue, pink, yellow], material: [cotton, silicone], size: small}
  needs: [the baby is dribbling everywhere, keep his clothes clean at dinner, the baby spits up, feeding time is messy, the baby is making a mess, feeding time]
  synonyms: [baby bib, dribble bib]
  graspable: true
- label: burp cloth
  category: baby care
  attributes: {colour: [white, grey, pink], material: [muslin, cotton], size: small}
  needs: [the baby threw up on my shoulder, burp the baby, wipe up the spit-up, protect my top while feeding, the baby is dribbling, wind the baby]
  synonyms: [muslin, muslin cloth, muslin square]
  graspable: true
- label: diaper
  category: baby care
  attributes: {colour: [white], material: [cotton, plastic], size: small}
  needs: [the baby needs changing, something smells like a dirty nappy, she's soaked through, change him before the nap, change the baby, the baby has a dirty nappy]
  synonyms: [nappy, nappies, diapers, pull-ups]
  graspable: true
- label: diaper cream
  category: baby care
  attributes: {colour: [white, blue, yellow], material: [plastic], size: small}
  needs: [the baby has nappy rash, his bottom is red and sore, protect her skin at changing time, soothe the rash, the baby's bottom is sore, nappy rash]
  synonyms: [nappy cream, rash cream, sudocrem, barrier cream]
  graspable: true
- label: changing mat
  category: baby care
  attributes: {colour: [white, grey, multicoloured], material: [plastic, foam], size: large}
  needs: [change the baby's nappy, somewhere clean to lay the baby, change him on the floor, a wipeable surface for the baby, change the baby, somewhere to change the nappy]
  synonyms: [changing pad, baby changing mat]
  graspable: true
- label: baby wipes
  category: baby care
  attributes: {colour: [white, blue, green], material: [plastic, fabric], size: small}
  needs: [clean the baby's bottom, wipe her messy face, he's covered in banana, clean up after the nappy change, wipe the baby, clean the baby's hands]
  synonyms: [baby wipes pack, nappy wipes]
  graspable: true
- label: baby spoon
  category: baby care
  attributes: {colour: [blue, pink, green, orange], material: [silicone, plastic], size: small}
  needs: [feed the baby her puree, spoon feed the toddler, start the baby on solids, give the baby some yogurt, feed the baby, spoon feed my daughter]
  synonyms: [weaning spoon, soft tip spoon]
  graspable: true
- label: baby blanket
  category: baby care
  attributes: {colour: [white, pink, blue, yellow], material: [cotton, fleece, wool], size: medium}
  needs: [keep the baby warm in the pram, swaddle the newborn, the baby feels cold, tuck her in for a nap, the baby is cold, wrap the baby up]
  synonyms: [swaddle, baby shawl, cot blanket]
  graspable: true
- label: baby carrier
  category: baby care
  attributes: {colour: [grey, black, blue], material: [fabric], size: medium}
  needs: [carry the baby hands free, the baby only sleeps when held, take the baby on the walk, keep him close while I cook, the baby wants to be held, go for a walk with the baby]
  synonyms: [baby sling, ergobaby, papoose]
  graspable: true
- label: baby shampoo
  category: baby care
  attributes: {colour: [yellow, white, clear], material: [plastic], size: small}
  needs: [bath time for the baby, wash the baby's hair, no tears shampoo, the baby has cradle cap, wash the baby's hair gently, it's bath night for the baby]
  synonyms: [baby bath wash, baby wash]
  graspable: true
- label: baby thermometer
  category: baby care
  attributes: {colour: [white, blue, yellow], material: [plastic], size: small}
  needs: [the baby feels hot, check the baby's temperature, is the bath too hot for her, she's been grizzly all day, check the baby's bath water, she feels warm to touch]
  synonyms: [bath thermometer, forehead thermometer]
  graspable: true
- label: breast pump
  category: baby care
  attributes: {colour: [white, clear], material: [plastic, silicone], size: medium}
  needs: [express some milk, I'm going back to work and need to store milk, I feel engorged, build up a milk supply, express milk for the baby, I'm going back to work]
  synonyms: [milk pump]
  graspable: true
- label: nursing pillow
  category: baby care
  attributes: {colour: [grey, white, multicoloured], material: [cotton, foam], size: large}
  needs: [my arms ache from feeding, support the baby during feeds, prop the baby up, breastfeed comfortably, feed the baby, support the baby]
  synonyms: [feeding pillow, boppy]
  graspable: true
- label: baby rattle
  category: toy
  attributes: {colour: [multicoloured, yellow, red], material: [plastic, wood], size: small}
  needs: [entertain the baby, distract her while I change her, the baby is bored, make the baby smile, keep the baby amused, the baby is grumpy]
  synonyms: [rattle, shaker]
  graspable: true
- label: stroller
  category: baby care
  attributes: {colour: [black, grey, navy], material: [aluminium, fabric], size: large}
  needs: [take the baby for a walk, the toddler is tired of walking, get to the park with the baby, rock him to sleep outside]
  synonyms: [pram, pushchair, buggy, baby stroller]
  hazards: [heavy]
  graspable: false
- label: crib
  category: furniture
  attributes: {colour: [white, wood, grey], material: [wood], size: large}
  needs: [put the baby down to sleep, the baby is asleep in my arms, a safe place for her nap, bedtime for the baby, put the baby to bed, the baby needs a nap]
  synonyms: [cot, baby bed, cradle]
  graspable: false
- label: high chair
  category: furniture
  attributes: {colour: [white, grey, wood], material: [plastic, wood], size: large}
  needs: [feed the baby at the table, sit the toddler down for lunch, the baby is ready for dinner, keep him still while he eats, feed the toddler, a seat for the baby]
  synonyms: [highchair, feeding chair, booster seat]
  graspable: false
- label: teddy bear
  category: toy
  attributes: {colour: [brown, beige, white], material: [plush, fabric], size: medium}
  needs: [she can't sleep without her bear, cheer up my little boy, something to cuddle, my daughter had a nightmare, a present for a new baby, my son is upset, comfort my daughter, she wants something to hug, the child is scared, something soft to cuddle, my daughter is crying]
  synonyms: [teddy, stuffed bear, bear, soft toy]
  graspable: true
- label: stuffed animal
  category: toy
  attributes: {colour: [multicoloured, pink, grey], material: [plush, fabric], size: medium}
  needs: [something to cuddle at night, a comfort toy for the hospital visit, he wants his bunny, a soft toy for the baby, something to cuddle, my son wants his toy]
  synonyms: [plush toy, cuddly toy, plushie, stuffy]
  graspable: true
- label: toy car
  category: toy
  attributes: {colour: [red, blue, yellow], material: [metal, plastic], size: small}
  needs: [my son wants to play, a toy to race on the floor, keep the toddler busy, he loves cars, something to play with in the waiting room, keep my son entertained, he's bored, a present for my nephew, something for the boy to play with]
  synonyms: [matchbox car, hot wheels, little car, model car]
  hazards: [choking_risk]
  graspable: true
- label: toy train
  category: toy
  attributes: {colour: [red, blue, green], material: [wood, plastic], size: small}
  needs: [play trains with my son, build a railway on the rug, a toy for the toddler, he's obsessed with trains, play with trains]
  synonyms: [train set, wooden train, thomas the tank engine]
  graspable: true
- label: rubber duck
  category: toy
  attributes: {colour: [yellow], material: [rubber, vinyl], size: small}
  needs: [make bath time fun, the toddler won't get in the bath, a toy for the bath, keep the baby happy while I wash her, the baby loves bath time, make the kids laugh in the bath, something that floats]
  synonyms: [bath duck, rubber ducky, duckie]
  graspable: true
- label: building blocks
  category: toy
  attributes: {colour: [multicoloured], material: [wood, plastic], size: small}
  needs: [build a tower, keep the toddler busy, learn colours and shapes, play on the floor with the baby, build something, play with the toddler]
  synonyms: [blocks, wooden blocks, toy blocks, bricks]
  hazards: [choking_risk]
  graspable: true
- label: lego
  category: toy
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [build a spaceship, a rainy day project, the kids want to build something, make a castle, build something, play with the bricks]
  synonyms: [lego bricks, lego set, duplo]
  hazards: [choking_risk]
  graspable: true
- label: doll
  category: toy
  attributes: {colour: [pink, multicoloured], material: [plastic, fabric], size: medium}
  needs: [play house with my daughter, a toy for dress-up games, she wants to play mummies and babies, play tea party, play with my daughter, a toy for my niece]
  synonyms: [baby doll, barbie, dolly]
  graspable: true
- label: action figure
  category: toy
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [play superheroes, he wants to act out the film, a toy for his birthday, play battles on the carpet, my son wants to play heroes, a toy for the battle game]
  synonyms: [superhero figure, toy soldier, action man]
  hazards: [choking_risk]
  graspable: true
- label: puzzle
  category: toy
  attributes: {colour: [multicoloured], material: [cardboard, wood], size: medium}
  needs: [something to do on a rainy afternoon, keep grandad's mind sharp, a quiet activity for the kids, I'm bored, something to do, keep me occupied]
  synonyms: [jigsaw, jigsaw puzzle]
  hazards: [choking_risk]
  graspable: true
- label: board game
  category: game
  attributes: {colour: [multicoloured], material: [cardboard], size: large}
  needs: [family games night, something to play together, the kids are bored, play monopoly, a game for a rainy day, play a game together, entertain the guests]
  synonyms: [monopoly, scrabble, cluedo, game]
  graspable: true
- label: playing cards
  category: game
  attributes: {colour: [red, blue, white], material: [card], size: small}
  needs: [play a card game, a game of poker, play snap with the kids, pass the time on the train, do a magic trick, a card game, play solitaire, a game of cards]
  synonyms: [deck of cards, pack of cards, cards]
  graspable: true
- label: dice
  category: game
  attributes: {colour: [white, red, multicoloured], material: [plastic, wood], size: small}
  needs: [play the board game, it's my turn to roll, play yahtzee, decide who goes first, roll for the game, we lost the die for ludo, play a dice game]
  synonyms: [die, a dice, pair of dice]
  hazards: [choking_risk]
  graspable: true
- label: chess set
  category: game
  attributes: {colour: [black, white, wood], material: [wood, plastic], size: medium}
  needs: [play a game of chess, teach my son chess, a thinking game, practise my openings, a game of chess, teach me chess, a strategy game for two, a quiet game with grandad]
  synonyms: [chess, chess board, chessboard]
  graspable: true
- label: rubik's cube
  category: toy
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [something to fiddle with, a puzzle to solve, keep my hands busy, I'm bored on the bus, solve a puzzle, something to twist]
  synonyms: [puzzle cube, magic cube, speed cube]
  graspable: true
- label: fidget spinner
  category: toy
  attributes: {colour: [multicoloured, blue, black], material: [plastic, metal], size: small}
  needs: [something to fidget with, I can't sit still, calm my nerves, keep my hands busy in class]
  synonyms: [fidget toy, pop it, spinner]
  graspable: true
- label: yo-yo
  category: toy
  attributes: {colour: [red, blue, multicoloured], material: [plastic, wood], size: small}
  needs: [practise some tricks, something fun to play with, an old school toy, keep the kids entertained]
  synonyms: [yoyo]
  graspable: true
- label: kite
  category: toy
  attributes: {colour: [multicoloured, red], material: [nylon, fibreglass], size: large}
  needs: [it's a windy day, fun at the beach, fly something in the park, a trip to the hill with the kids, fly a kite, a windy day at the park]
  synonyms: []
  graspable: true
- label: bubble wand
  category: toy
  attributes: {colour: [multicoloured, pink, blue], material: [plastic], size: small}
  needs: [blow bubbles in the garden, entertain the toddler, fun at the party, the baby loves bubbles, make some bubbles, entertain the little ones]
  synonyms: [bubbles, bubble mix]
  graspable: true
- label: play dough
  category: toy
  attributes: {colour: [multicoloured], material: [dough], size: small}
  needs: [make shapes with the kids, something squishy to play with, a messy craft afternoon, keep the toddler busy]
  synonyms: [playdoh, play-doh, plasticine, dough]
  graspable: true
- label: toy dinosaur
  category: toy
  attributes: {colour: [green, brown, orange], material: [plastic], size: small}
  needs: [he loves dinosaurs, play jurassic park, a toy for the sandpit, roar at his sister]
  synonyms: [dinosaur, t-rex, dino]
  graspable: true
- label: toy robot
  category: toy
  attributes: {colour: [silver, blue, red], material: [plastic, metal], size: small}
  needs: [a cool toy for my nephew, play robots, learn to code with a toy, something that moves and beeps]
  synonyms: [robot toy]
  graspable: true
- label: water gun
  category: toy
  attributes: {colour: [orange, blue, green], material: [plastic], size: medium}
  needs: [a water fight in the garden, cool down on a hot day, play with the kids in the paddling pool, splash my brother, a water fight, squirt the kids]
  synonyms: [water pistol, squirt gun, super soaker]
  graspable: true
- label: toy xylophone
  category: toy
  attributes: {colour: [multicoloured], material: [wood, metal], size: medium}
  needs: [make some music with the toddler, a noisy toy for the baby, learn the notes, play a tune]
  synonyms: [glockenspiel, xylophone]
  graspable: true
- label: shape sorter
  category: toy
  attributes: {colour: [multicoloured], material: [wood, plastic], size: medium}
  needs: [teach the toddler shapes, keep the baby busy, a learning toy, practise putting things in holes]
  synonyms: [sorting cube, shape box]
  graspable: true
- label: stacking cups
  category: toy
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [a toy for the baby, build a tower, play in the bath, teach sizes and colours]
  synonyms: [stacking rings, stacker]
  graspable: true
- label: picture book
  category: toy
  attributes: {colour: [multicoloured], material: [cardboard, paper], size: medium}
  needs: [read a bedtime story, the toddler wants a story, calm the kids before bed, read to the baby, read to my son, a story before bed]
  synonyms: [story book, children's book, board book, bedtime story]
  graspable: true
- label: toy bucket
  category: toy
  attributes: {colour: [red, blue, yellow], material: [plastic], size: medium}
  needs: [build sandcastles, play at the beach, dig in the sandpit, collect shells, play in the sand, build a sandcastle]
  synonyms: [bucket and spade, sand bucket, beach bucket]
  graspable: true
- label: balloon
  category: toy
  attributes: {colour: [red, multicoloured, gold], material: [latex, foil], size: medium}
  needs: [decorate for the party, it's his birthday, make the room festive, a treat for the kids, decorate for a birthday, blow up something for the kids]
  synonyms: [balloons, party balloon]
  hazards: [choking_risk]
  graspable: true
- label: bottle warmer
  category: baby care
  attributes: {colour: [white, grey], material: [plastic], size: medium}
  needs: [warm the baby's milk, heat the bottle for the night feed, warm up the breast milk, take the chill off the formula]
  synonyms: [baby bottle warmer]
  hazards: [hot, electrical]
  graspable: true
- label: bottle steriliser
  category: baby care
  attributes: {colour: [white, blue], material: [plastic], size: large}
  needs: [sterilise the baby bottles, clean the dummies properly, get the bottles ready for tomorrow, kill germs on the breast pump parts]
  synonyms: [steriliser, sterilizer]
  hazards: [hot, electrical]
  graspable: false
- label: potty
  category: baby care
  attributes: {colour: [blue, pink, white, green], material: [plastic], size: medium}
  needs: [potty training, the toddler needs a wee, he says he needs to go, she wants to sit on the potty, the toddler needs to go, he says he needs a wee]
  synonyms: [potty chair, training potty]
  graspable: true
- label: changing bag
  category: baby care
  attributes: {colour: [black, grey, navy], material: [fabric], size: medium}
  needs: [pack for a day out with the baby, where are the nappies, bring the baby's things, we're going to see grandma]
  synonyms: [nappy bag, diaper bag]
  graspable: true
- label: baby grow
  category: baby care
  attributes: {colour: [white, blue, pink, grey], material: [cotton], size: small}
  needs: [the baby needs changing into clean clothes, she spat up on her outfit, dress the baby for bed, the baby leaked through]
  synonyms: [onesie, sleepsuit, babygrow, romper]
  graspable: true
- label: baby car seat
  category: baby care
  attributes: {colour: [black, grey], material: [plastic, fabric], size: large}
  needs: [take the baby in the car, drive the baby home from hospital, strap the toddler in safely, the baby is asleep in the car]
  synonyms: [car seat, infant carrier]
  hazards: [heavy]
  graspable: false
- label: play mat
  category: baby care
  attributes: {colour: [multicoloured], material: [foam, fabric], size: large}
  needs: [tummy time for the baby, somewhere soft for her to play, keep the baby busy on the floor, the floor is too hard for the baby]
  synonyms: [baby gym, activity mat, playmat]
  graspable: false
- label: baby socks
  category: baby care
  attributes: {colour: [white, pink, blue], material: [cotton], size: small}
  needs: [the baby's feet are cold, keep her toes warm, he keeps kicking his socks off, dress the baby]
  synonyms: [baby booties, booties]
  hazards: [choking_risk]
  graspable: true
- label: baby nail scissors
  category: baby care
  attributes: {colour: [white, pink, blue], material: [stainless steel, plastic], size: small}
  needs: [the baby is scratching her face, trim the baby's nails, his nails are sharp, cut the newborn's nails]
  synonyms: [baby clippers, baby nail file]
  graspable: true
- label: bouncy ball
  category: toy
  attributes: {colour: [multicoloured, red, blue], material: [rubber], size: small}
  needs: [something to bounce, play catch with the kids, a party bag toy, a game in the hallway]
  synonyms: [rubber ball, super ball, ball]
  hazards: [choking_risk]
  graspable: true
- label: beach ball
  category: toy
  attributes: {colour: [multicoloured], material: [vinyl], size: large}
  needs: [play at the beach, a game in the pool, throw something soft in the garden, fun at the pool party]
  synonyms: [inflatable ball, ball]
  graspable: false
- label: marbles
  category: toy
  attributes: {colour: [multicoloured, clear], material: [glass], size: small}
  needs: [play a game of marbles, build a marble run, an old fashioned game, fill the vase with something pretty]
  synonyms: [bag of marbles]
  hazards: [choking_risk, fragile]
  graspable: true
- label: slinky
  category: toy
  attributes: {colour: [silver, multicoloured], material: [metal, plastic], size: small}
  needs: [watch it walk down the stairs, something to fiddle with, a fun retro toy, entertain the kids]
  synonyms: [spring toy]
  graspable: true
- label: remote control car
  category: toy
  attributes: {colour: [red, blue, black], material: [plastic], size: medium}
  needs: [race the car round the garden, my son wants to drive his car, a fun toy for the park, play with the rc car, race the car]
  synonyms: [rc car, radio controlled car]
  hazards: [electrical]
  graspable: true
- label: puppet
  category: toy
  attributes: {colour: [multicoloured], material: [fabric, felt], size: medium}
  needs: [put on a puppet show, tell the kids a story, make the toddler laugh, practise speech with my son]
  synonyms: [hand puppet, finger puppet, glove puppet]
  graspable: true
- label: toy tea set
  category: toy
  attributes: {colour: [pink, white, multicoloured], material: [plastic, tin], size: medium}
  needs: [have a pretend tea party, play cafe with my daughter, the dolls want tea, play kitchens]
  synonyms: [tea party set, play tea set]
  hazards: [choking_risk]
  graspable: true
- label: toy drum
  category: toy
  attributes: {colour: [red, blue, multicoloured], material: [plastic, wood], size: medium}
  needs: [bang along to the music, a noisy toy for the toddler, play in the marching band, music time at home]
  synonyms: [drum, kids drum]
  graspable: true
- label: nerf gun
  category: toy
  attributes: {colour: [orange, blue, yellow], material: [plastic, foam], size: medium}
  needs: [a foam dart battle, play with my brother, target practice in the garden, a birthday present for my son]
  synonyms: [toy gun, foam blaster, dart gun]
  graspable: true
- label: dress-up costume
  category: toy
  attributes: {colour: [multicoloured, pink, red], material: [polyester, felt], size: medium}
  needs: [play princesses, get ready for the fancy dress party, world book day costume, play pirates, the kids want to play pretend, something to wear for halloween]
  synonyms: [costume, fancy dress, dressing up clothes]
  graspable: true
- label: magnetic tiles
  category: toy
  attributes: {colour: [multicoloured, clear], material: [plastic, magnets], size: small}
  needs: [build a house with the kids, a creative building toy, make shapes on the floor, keep my daughter busy]
  synonyms: [magna-tiles, magnetic blocks]
  hazards: [choking_risk]
  graspable: true
- label: scooter
  category: toy
  attributes: {colour: [pink, blue, black], material: [aluminium, plastic], size: large}
  needs: [ride to school, zoom along the pavement, a trip to the park, the kids want to ride outside]
  synonyms: [kick scooter, micro scooter]
  graspable: false
- label: hula hoop
  category: toy
  attributes: {colour: [multicoloured, pink, purple], material: [plastic], size: large}
  needs: [play in the garden, a fun workout, a game at the party, practise spinning]
  synonyms: [hoop]
  graspable: true
