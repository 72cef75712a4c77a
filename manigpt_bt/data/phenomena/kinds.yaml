# Kinds of thing. `labels` are the knowledge-base labels that fit the kind; `avoid` are
# knowledge-base categories whose objects might fit too, so none of them shares a table with a
# kind's case. `phrases` name the kind (noun phrases, so "can I have {phrase}" reads well).
# `action` is what the robot does when exactly one label in view fits: grasp when the kind is
# named (a fruit, a drink), confirm when only a function is given (something to cut with).
frames:
  - can i have {kind}
  - could you pass me {kind}
  - i'd like {kind} please
  - get me {kind}
  - "{kind} please"
  - grab me {kind}
  - i need {kind}
  - is there {kind} you could hand me
  - hand me {kind} would you
  - bring me {kind}
  - i want {kind}
  - could i get {kind}
  - pass {kind} over please
  - "{kind}, if you don't mind"
kinds:
  - name: fruit
    action: grasp
    phrases: [a piece of fruit, some fruit, a fruit, the fruit, something fruity to eat]
    labels: [apple, banana, orange, pear, lemon, lime, grapes, strawberries, peach, avocado, mango, watermelon, kiwi, plum, pineapple, cherries, blueberries, coconut]
    avoid: [food, drink]
  - name: vegetable
    action: grasp
    phrases: [a vegetable, some veg, the vegetable, a veggie]
    labels: [carrot, cucumber, potato, onion, bell pepper, broccoli, lettuce, corn, celery, cabbage, cauliflower, zucchini, eggplant, spinach]
    avoid: [food, drink]
  - name: drink
    action: grasp
    phrases: [a drink, something to drink, a beverage, the drink]
    labels: [water bottle, reusable water bottle, milk carton, milk bottle, juice box, orange juice, apple juice, soda can, soda bottle, sparkling water, energy drink, sports drink, coffee cup, iced tea, coconut water, smoothie, protein shake, kombucha, lemonade]
    avoid: [drink, food]
  - name: toy
    action: grasp
    phrases: [a toy, the toy, something to play with, a plaything]
    labels: [teddy bear, stuffed animal, toy car, toy train, rubber duck, building blocks, doll, action figure, toy dinosaur, toy robot, yo-yo, bouncy ball, slinky, puppet, fidget spinner]
    avoid: [toy, game, baby care, sports]
  - name: instrument
    action: grasp
    phrases: [an instrument, the instrument, a musical instrument, something to make music with]
    labels: [ukulele, flute, harmonica, tambourine, maracas, recorder, triangle, toy xylophone]
    avoid: [musical instrument, toy]
  - name: utensil
    action: grasp
    phrases: [a piece of cutlery, some cutlery, an eating utensil]
    labels: [fork, spoon, butter knife, teaspoon, soup spoon, chopsticks, steak knife, plastic cutlery]
    avoid: [tableware, kitchenware]
  - name: medicine
    action: grasp
    phrases: [my medicine, some medicine, the medication, my meds]
    labels: [painkillers, cough syrup, allergy tablets, antacid, pill bottle, cold and flu sachets]
    avoid: [medical, toiletry]
  - name: snack
    action: grasp
    phrases: [a snack, something to snack on, a little snack, the snack]
    labels: [chips, popcorn, pretzels, crackers, granola bar, chocolate bar, cookies, nuts, candy, rice cakes]
    avoid: [food, drink]
  - name: sweet
    action: grasp
    phrases: [something sweet, a sweet treat, a treat]
    labels: [chocolate bar, candy, donut, cookies, cake, muffin]
    avoid: [food, drink]
  - name: headwear
    action: grasp
    phrases: [a hat, something for my head, some headwear]
    labels: [cap, sunhat, swim cap, beanie]
    avoid: [clothing, accessory]
  - name: cut
    action: confirm
    phrases: [something to cut with, something sharp to cut this, a thing that cuts, something to slice this]
    labels: [scissors, kitchen knife, bread knife, paring knife, utility knife, kitchen shears, fabric scissors, craft knife, pocket knife, pizza cutter]
    avoid: [kitchenware, tool, stationery, tableware, art supply, camping]
  - name: write
    action: confirm
    phrases: [something to write with, a thing to write with, something to jot this down with]
    labels: [pen, pencil, mechanical pencil, marker, fountain pen, whiteboard marker, highlighter, chalk]
    avoid: [stationery, art supply, office]
  - name: light
    action: confirm
    phrases: [something to light the candle with, something to make fire with, a light for this]
    labels: [lighter, matches]
    avoid: [household, kitchenware, camping, decoration]
  - name: wipe
    action: confirm
    phrases: [something to wipe this up with, something to clean this spill, a thing to mop this up]
    labels: [paper towel, tea towel, sponge, cloth, napkin, wet wipes, tissue box, kitchen roll]
    avoid: [cleaning, toiletry, kitchenware, tableware, baby care, household]
  - name: open
    action: confirm
    phrases: [something to open this bottle, a thing to get this lid off]
    labels: [bottle opener, corkscrew, can opener]
    avoid: [kitchenware, tableware]
  - name: stick
    action: confirm
    phrases: [something to stick these together, something to glue this, a thing to fix this paper]
    labels: [tape dispenser, glue stick, duct tape, super glue, masking tape, stapler]
    avoid: [stationery, tool, art supply, office]
  - name: hold_hair
    action: confirm
    phrases: [something to tie my hair back, a thing to keep my hair out of my face]
    labels: [hair tie, hair clip, headband, scrunchie]
    avoid: [toiletry, accessory]
  - name: measure
    action: confirm
    phrases: [something to measure this with, a thing to check how long this is]
    labels: [ruler, tape measure, measuring tape]
    avoid: [stationery, tool, art supply]
