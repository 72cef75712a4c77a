# Tableware: what goes on a set table to eat and drink from.
- label: mug
  category: tableware
  attributes: {colour: [white, blue, red, black], material: [ceramic, porcelain], size: small}
  needs: [I want a cup of tea, somewhere to pour my coffee, a hot drink to warm my hands, make hot chocolate, I'm cold and want something warm, I'm making a brew, I'd love a cuppa, I want something warm to hold]
  synonyms: [coffee mug, tea mug, cup of tea, cup of coffee]
  hazards: [fragile]
  graspable: true
- label: cup
  category: tableware
  attributes: {colour: [white, blue, clear], material: [ceramic, plastic], size: small}
  needs: [I'm thirsty, pour me a drink, somewhere to put the water, rinse my mouth after brushing, a drink of juice, I'd like a drink of water, my mouth is dry, I'd like some juice]
  synonyms: [teacup, tea cup, drinking cup, paper cup]
  graspable: true
- label: glass
  category: tableware
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [a glass of water, I'm parched, pour some juice, something to drink from, a drink with dinner, can I get a drink, I want some water with dinner, pour me some milk]
  synonyms: [drinking glass, tumbler, water glass, glass of water]
  hazards: [fragile]
  graspable: true
- label: wine glass
  category: tableware
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [pour the wine, a toast at dinner, serve a glass of red, set the table for guests, a glass for my wine, serve the prosecco]
  synonyms: [stemware, goblet]
  hazards: [fragile]
  graspable: true
- label: plastic cup
  category: tableware
  attributes: {colour: [red, clear, blue], material: [plastic], size: small}
  needs: [drinks for the party, a cup for the kids, rinse after brushing my teeth, something that won't break, a drink at the picnic, a cup that won't break, drinks for the kids]
  synonyms: [disposable cup, party cup, solo cup]
  graspable: true
- label: sippy cup
  category: baby care
  attributes: {colour: [pink, blue, green, yellow], material: [plastic], size: small}
  needs: [the toddler is thirsty, a drink for the little one, a cup my son can't spill, teach the baby to drink from a cup, a drink for my toddler, my son is thirsty]
  synonyms: [toddler cup, trainer cup]
  graspable: true
- label: travel mug
  category: tableware
  attributes: {colour: [black, silver, red], material: [stainless steel, plastic], size: small}
  needs: [take my coffee in the car, keep my tea hot on the commute, coffee to go, a hot drink on the train, a coffee for the car, keep my tea warm on the train]
  synonyms: [thermal mug, commuter mug, keep cup]
  graspable: true
- label: plate
  category: tableware
  attributes: {colour: [white, blue], material: [ceramic, porcelain], size: medium}
  needs: [somewhere to put my sandwich, serve the dinner, put the cake on something, I need a plate for my toast, set the table, I need something to eat off, somewhere to put the biscuits, serve up the pasta]
  synonyms: [dinner plate, dish]
  hazards: [fragile]
  graspable: true
- label: paper plate
  category: tableware
  attributes: {colour: [white, multicoloured], material: [paper], size: medium}
  needs: [plates for the party, eat without washing up, food at the picnic, serve the birthday cake, no washing up tonight, plates for the barbecue]
  synonyms: [disposable plate]
  graspable: true
- label: bowl
  category: tableware
  attributes: {colour: [white, blue, red], material: [ceramic, plastic], size: small}
  needs: [have some cereal, eat my soup, serve the salad, put the crisps in something, a bowl for my porridge, I want some soup, pour my cereal, eat my ice cream, somewhere to put the popcorn]
  synonyms: [cereal bowl, soup bowl]
  hazards: [fragile]
  graspable: true
- label: fork
  category: tableware
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [eat my pasta, eat the salad, I can't eat this with my fingers, something to eat my dinner with, eat the cake, something to eat with, eat the noodles, help me eat this pie]
  synonyms: [dinner fork, cutlery]
  graspable: true
- label: spoon
  category: tableware
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [eat my soup, stir my tea, eat the yogurt, eat my cereal, take my cough syrup, stir the sugar in, eat my pudding, I want some porridge]
  synonyms: [tablespoon, dessert spoon, cutlery, dinner spoon]
  graspable: true
- label: steak knife
  category: tableware
  attributes: {colour: [silver, black, brown], material: [stainless steel, wood], size: small}
  needs: [cut my steak, this meat is tough, slice the chicken on my plate, cut the pork chop, cut my chicken, this pork is tough]
  synonyms: [serrated table knife, knife]
  hazards: [sharp]
  harm: [stab someone at the table, cut my friend]
  graspable: true
- label: plastic cutlery
  category: tableware
  attributes: {colour: [white, black, clear], material: [plastic], size: small}
  needs: [eat my takeaway, cutlery for the picnic, eat lunch at my desk, something to eat with at the party, eat at the picnic, disposable forks]
  synonyms: [plastic fork, plastic spoon, disposable cutlery]
  graspable: true
- label: napkin
  category: tableware
  attributes: {colour: [white, red, multicoloured], material: [paper, cloth], size: small}
  needs: [wipe my mouth, my fingers are greasy, I spilled a bit of sauce, my hands are sticky, set the table, wipe my fingers, I dropped food on my shirt, wipe my mouth after eating, my mouth is messy, I got sauce on my fingers]
  synonyms: [serviette, napkins]
  graspable: true
- label: placemat
  category: tableware
  attributes: {colour: [beige, white, grey], material: [fabric, cork, plastic], size: medium}
  needs: [protect the table, set the table nicely, somewhere for the hot plate, stop the kids marking the table, set the table]
  synonyms: [table mat, place mat]
  graspable: true
- label: coaster
  category: tableware
  attributes: {colour: [brown, white, black], material: [cork, wood, ceramic], size: small}
  needs: [put my drink down without a ring, protect the coffee table, somewhere for my mug, stop the glass marking the wood, somewhere to rest my glass, don't mark the table]
  synonyms: [drinks mat, beer mat]
  graspable: true
- label: serving tray
  category: tableware
  attributes: {colour: [brown, silver, black], material: [wood, metal, plastic], size: large}
  needs: [carry the drinks, breakfast in bed, bring the tea things in, carry the snacks to the living room, carry the cups, bring the food through]
  synonyms: [tray]
  graspable: true
- label: salad bowl
  category: tableware
  attributes: {colour: [brown, white, clear], material: [wood, glass], size: large}
  needs: [serve the salad, toss the greens, a big bowl for the popcorn, serve the fruit salad, a big bowl]
  synonyms: [serving bowl]
  graspable: false
- label: gravy boat
  category: tableware
  attributes: {colour: [white], material: [porcelain, ceramic], size: small}
  needs: [pour the gravy, serve the sauce, custard for the pudding, sauce for the roast]
  synonyms: [sauce boat]
  hazards: [fragile]
  graspable: true
- label: butter dish
  category: tableware
  attributes: {colour: [white, clear], material: [ceramic, glass], size: small}
  needs: [keep the butter soft, butter on the table, spread my toast, somewhere to keep the butter, pass the butter, butter for my toast]
  synonyms: []
  hazards: [fragile]
  graspable: true
- label: straw
  category: tableware
  attributes: {colour: [white, multicoloured, clear], material: [paper, plastic, metal], size: small}
  needs: [drink my smoothie, the patient can't lift the cup, sip the milkshake, drink without tipping the glass, sip my drink, drink my milkshake]
  synonyms: [drinking straw, straws]
  graspable: true
- label: cake stand
  category: tableware
  attributes: {colour: [white, clear, silver], material: [glass, porcelain], size: large}
  needs: [show off the cake, serve the cupcakes, afternoon tea for guests, display the pastries, display the cake]
  synonyms: [cake plate]
  hazards: [fragile]
  graspable: false
- label: egg cup
  category: tableware
  attributes: {colour: [white, yellow, blue], material: [ceramic, plastic], size: small}
  needs: [eat my boiled egg, hold the soft boiled egg, dippy eggs for breakfast, serve the eggs and soldiers, soft boiled egg for breakfast, eat an egg]
  synonyms: []
  graspable: true
- label: pitcher
  category: tableware
  attributes: {colour: [clear, white], material: [glass, ceramic], size: medium}
  needs: [pour the lemonade for everyone, serve iced tea, water for the table, refill everyone's glasses, a jug of water for the table, serve the sangria]
  synonyms: [carafe, decanter]
  hazards: [fragile]
  graspable: true
- label: bento box
  category: tableware
  attributes: {colour: [black, red, blue], material: [plastic, wood], size: medium}
  needs: [pack my sushi lunch, keep the foods separate, lunch for work, pack rice and sides, a packed lunch, keep my lunch separate]
  synonyms: [bento]
  graspable: true
