# Food: fruit, vegetables, bread, snacks, pantry staples and condiments.
- label: apple
  category: food
  attributes: {colour: [red, green, yellow], material: [fruit], size: small}
  needs: [I'm hungry, I want a healthy snack, something crunchy to eat, a piece of fruit, something for my lunchbox, I skipped breakfast, my stomach is rumbling, I could do with some fruit, something to keep me going till dinner]
  synonyms: [red apple, green apple, fruit, apples]
  graspable: true
- label: banana
  category: food
  attributes: {colour: [yellow, green], material: [fruit], size: small}
  needs: [I'm starving, quick energy before my run, something sweet but healthy, I need potassium, a snack I can peel, something soft to eat, I'm running on empty, my legs are cramping after the run, something easy on my stomach, make banana bread, something to mash for the baby]
  synonyms: [ripe banana, fruit, bananas]
  graspable: true
- label: orange
  category: food
  attributes: {colour: [orange], material: [fruit], size: small}
  needs: [I want some vitamin c, I feel a cold coming on, a juicy snack, something fresh and citrusy, I'm peckish, something to peel and share, something juicy to eat, I'm craving something sweet and tangy]
  synonyms: [mandarin, citrus fruit, fruit, oranges, satsuma, clementine]
  graspable: true
- label: pear
  category: food
  attributes: {colour: [green, yellow, brown], material: [fruit], size: small}
  needs: [I'm a bit hungry, a sweet juicy snack, a piece of fruit, something light to eat, fruit for my lunch, my tummy is rumbling, something fresh to munch]
  synonyms: [fruit]
  graspable: true
- label: lemon
  category: food
  attributes: {colour: [yellow], material: [fruit], size: small}
  needs: [I need some juice for my tea, squeeze over the fish, make lemonade, the recipe needs zest, my tea needs something sour, freshen up a glass of water, my water tastes boring, make a hot honey and lemon for my cold]
  synonyms: [citrus]
  graspable: true
- label: lime
  category: food
  attributes: {colour: [green], material: [fruit], size: small}
  needs: [a wedge for my drink, squeeze over the tacos, the recipe calls for lime juice, make a mojito, something sour for the guacamole]
  synonyms: [citrus]
  graspable: true
- label: grapes
  category: food
  attributes: {colour: [green, red, purple], material: [fruit], size: small}
  needs: [something to nibble on, a snack to share, something sweet and fresh, fruit for the cheese board, I'm peckish, a healthy snack for the kids, something cold and sweet]
  synonyms: [bunch of grapes, fruit, grape]
  hazards: [choking_risk]
  graspable: true
- label: strawberries
  category: food
  attributes: {colour: [red], material: [fruit], size: small}
  needs: [something sweet for dessert, topping for my yoghurt, a fruity snack, berries for the pancakes, I fancy something fresh, make a smoothie, dip them in chocolate]
  synonyms: [punnet of strawberries, berries, strawberry]
  graspable: true
- label: peach
  category: food
  attributes: {colour: [orange, pink, yellow], material: [fruit], size: small}
  needs: [a soft juicy snack, something sweet to eat, a piece of fruit, fruit for my breakfast, I'm hungry]
  synonyms: [nectarine, fruit]
  graspable: true
- label: avocado
  category: food
  attributes: {colour: [green, dark green], material: [fruit], size: small}
  needs: [make guacamole, something for my toast, healthy fats for lunch, add to the salad, something creamy on my sandwich, a healthy breakfast, mash it on toast]
  synonyms: [avo]
  graspable: true
- label: mango
  category: food
  attributes: {colour: [yellow, orange, green], material: [fruit], size: small}
  needs: [something tropical to eat, a sweet snack, fruit for a smoothie, dessert that's healthy, I'm hungry]
  synonyms: [fruit]
  graspable: true
- label: watermelon
  category: food
  attributes: {colour: [green], material: [fruit], size: large}
  needs: [something refreshing on a hot day, fruit for the picnic, I'm thirsty and hungry, a big fruit to share, dessert for a barbecue]
  synonyms: [melon]
  hazards: [heavy]
  graspable: false
- label: tomato
  category: food
  attributes: {colour: [red], material: [vegetable], size: small}
  needs: [slice it for the sandwich, make a salad, the sauce needs tomatoes, something for my burger, a fresh ingredient for dinner, make a fresh salsa, a topping for the bruschetta]
  synonyms: [vine tomato, tomatoes]
  graspable: true
- label: carrot
  category: food
  attributes: {colour: [orange], material: [vegetable], size: small}
  needs: [a crunchy healthy snack, something for the soup, feed the rabbit, dip it in hummus, chop it for the stew, the kids need a healthy snack, grate some for the cake]
  synonyms: [veg, carrots]
  graspable: true
- label: cucumber
  category: food
  attributes: {colour: [green], material: [vegetable], size: small}
  needs: [slice it for the salad, something cool and crunchy, put slices on my tired eyes, add to my sandwich, make tzatziki]
  synonyms: [cuke]
  graspable: true
- label: potato
  category: food
  attributes: {colour: [brown, yellow, red], material: [vegetable], size: small}
  needs: [make mashed potatoes, bake something for dinner, make chips, something filling for supper, add to the stew, bake a jacket potato, make roast potatoes for sunday lunch]
  synonyms: [spud, potatoes]
  graspable: true
- label: onion
  category: food
  attributes: {colour: [brown, white, red], material: [vegetable], size: small}
  needs: [start the sauce, chop something for the stir fry, the recipe needs an onion, add flavour to the soup, make onion rings, fry some onions for the burgers, make french onion soup]
  synonyms: []
  graspable: true
- label: garlic
  category: food
  attributes: {colour: [white, purple], material: [vegetable], size: small}
  needs: [make garlic bread, add flavour to the pasta, the recipe needs a clove, season the roast, flavour the stir fry]
  synonyms: [garlic bulb, clove of garlic]
  graspable: true
- label: bell pepper
  category: food
  attributes: {colour: [red, green, yellow, orange], material: [vegetable], size: small}
  needs: [chop something for the fajitas, add colour to the salad, stuff it for dinner, a crunchy raw snack, something for the stir fry]
  synonyms: [capsicum, pepper, sweet pepper]
  graspable: true
- label: broccoli
  category: food
  attributes: {colour: [green], material: [vegetable], size: small}
  needs: [some greens for dinner, steam a vegetable, eat more vegetables, something for the stir fry, a healthy side dish]
  synonyms: [veg]
  graspable: true
- label: lettuce
  category: food
  attributes: {colour: [green], material: [vegetable], size: medium}
  needs: [make a salad, a leaf for my burger, something green for the sandwich, a light lunch, wrap the filling]
  synonyms: [head of lettuce, salad]
  graspable: true
- label: corn
  category: food
  attributes: {colour: [yellow], material: [vegetable], size: small}
  needs: [something to grill at the barbecue, a side for dinner, something sweet and buttery, add to the salsa]
  synonyms: [corn on the cob, sweetcorn]
  graspable: true
- label: mushrooms
  category: food
  attributes: {colour: [white, brown], material: [vegetable], size: small}
  needs: [topping for the pizza, add to the omelette, something for the risotto, fry them with breakfast]
  synonyms: [punnet of mushrooms, mushroom]
  graspable: true
- label: bread
  category: food
  attributes: {colour: [brown, white], material: [bread], size: medium}
  needs: [make a sandwich, I want some toast, something to dip in the soup, feed the ducks, mop up the sauce, make breakfast, I want a slice of toast, something to go with the butter, make cheese on toast]
  synonyms: [loaf, loaf of bread, sliced bread]
  graspable: true
- label: baguette
  category: food
  attributes: {colour: [golden, brown], material: [bread], size: medium}
  needs: [bread for the cheese, something to go with the soup, make garlic bread, a crusty snack, bread for the picnic]
  synonyms: [french stick, french bread]
  graspable: true
- label: bagel
  category: food
  attributes: {colour: [golden, brown], material: [bread], size: small}
  needs: [something for breakfast, I want something with cream cheese, a chewy snack, something to toast, toast something for breakfast, a bagel with salmon]
  synonyms: []
  graspable: true
- label: croissant
  category: food
  attributes: {colour: [golden], material: [pastry], size: small}
  needs: [a buttery breakfast, something to go with my coffee, a pastry treat, a quick bite in the morning, a continental breakfast, something flaky and buttery]
  synonyms: [pastry]
  graspable: true
- label: muffin
  category: food
  attributes: {colour: [brown, golden], material: [baked goods], size: small}
  needs: [a treat with my coffee, something sweet for breakfast, I'm peckish, a snack for the afternoon, a sweet treat, breakfast on the run]
  synonyms: [cupcake, blueberry muffin]
  graspable: true
- label: donut
  category: food
  attributes: {colour: [pink, brown, golden], material: [baked goods], size: small}
  needs: [I've got a sweet tooth, a treat for the office, something sugary with my coffee, cheer myself up, I deserve a treat, something sugary]
  synonyms: [doughnut]
  graspable: true
- label: cake
  category: food
  attributes: {colour: [white, brown, pink], material: [baked goods], size: medium}
  needs: [it's someone's birthday, dessert for the party, something sweet to celebrate, a slice with tea, something for dessert, a sweet slice for the guests]
  synonyms: [birthday cake, sponge cake]
  graspable: false
- label: cookies
  category: food
  attributes: {colour: [brown, golden], material: [baked goods], size: small}
  needs: [something to dunk in my tea, a sweet snack, I've got the munchies, something for the kids' snack time, something sweet with my coffee, I fancy a biscuit]
  synonyms: [biscuits, pack of cookies, cookie, biscuit]
  graspable: true
- label: crackers
  category: food
  attributes: {colour: [golden, beige], material: [baked goods], size: small}
  needs: [something to go with the cheese, settle my stomach, a light snack, something plain to eat when I feel sick, my stomach is upset, I feel nauseous, something bland to nibble]
  synonyms: [box of crackers, cream crackers]
  graspable: true
- label: chocolate bar
  category: food
  attributes: {colour: [brown, purple, red], material: [chocolate], size: small}
  needs: [I'm craving something sweet, I need cheering up, a treat after a long day, quick sugar for energy, something to share at the movies, I need some chocolate, something sweet, I'm feeling down, a sugar hit]
  synonyms: [chocolate, candy bar, bar of chocolate]
  graspable: true
- label: candy
  category: food
  attributes: {colour: [multicoloured], material: [sugar], size: small}
  needs: [something sweet to suck on, a treat for the kids, my mouth tastes bad, sugar on a long drive, something sweet to suck, I want a sweet]
  synonyms: [sweets, lollies, bag of sweets]
  hazards: [choking_risk]
  graspable: true
- label: granola bar
  category: food
  attributes: {colour: [brown, golden], material: [oats], size: small}
  needs: [a snack for the hike, quick breakfast on the go, something to eat before the gym, I'm hungry between meetings, energy for the afternoon, a snack before my workout, I'm hungry on the go, something to keep me going]
  synonyms: [cereal bar, energy bar, flapjack, snack bar]
  graspable: true
- label: chips
  category: food
  attributes: {colour: [yellow, red, blue], material: [potato], size: small}
  needs: [something salty to snack on, snacks for movie night, I've got the munchies, something crunchy, nibbles for the party, I want something salty, crisps with my sandwich, munchies for the game]
  synonyms: [crisps, bag of chips, potato chips]
  graspable: true
- label: popcorn
  category: food
  attributes: {colour: [white, yellow], material: [corn], size: small}
  needs: [a snack for the movie, something to munch while watching tv, a light salty snack, something to share on film night, film night snack, I'm watching a movie]
  synonyms: [bag of popcorn]
  hazards: [choking_risk]
  graspable: true
- label: pretzels
  category: food
  attributes: {colour: [brown], material: [baked goods], size: small}
  needs: [a salty snack, something to go with beer, I'm a bit peckish, something crunchy to munch]
  synonyms: [bag of pretzels]
  graspable: true
- label: nuts
  category: food
  attributes: {colour: [brown, beige], material: [nuts], size: small}
  needs: [a protein snack, something to nibble on, a healthy snack at my desk, trail mix for the hike, protein between meals, something savoury to nibble]
  synonyms: [mixed nuts, almonds, peanuts, cashews]
  hazards: [choking_risk]
  graspable: true
- label: cereal box
  category: food
  attributes: {colour: [red, yellow, blue, multicoloured], material: [cardboard], size: medium}
  needs: [I want breakfast, something quick in the morning, a bowl of cereal, a midnight snack, breakfast for the kids, I'm hungry this morning, the kids want breakfast, something crunchy in a bowl]
  synonyms: [cereal, box of cereal, cornflakes]
  graspable: true
- label: oatmeal
  category: food
  attributes: {colour: [beige], material: [oats], size: medium}
  needs: [a warm breakfast, make porridge, something filling in the morning, bake oat cookies, a healthy start to the day, something warm for breakfast, keep me full till lunch]
  synonyms: [oats, porridge oats, rolled oats]
  graspable: true
- label: rice bag
  category: food
  attributes: {colour: [white], material: [plastic], size: medium}
  needs: [cook rice for dinner, a side for the curry, make fried rice, make sushi, dry out my wet phone, make a risotto, a side for the stir fry]
  synonyms: [rice, bag of rice]
  graspable: true
- label: pasta
  category: food
  attributes: {colour: [yellow, beige], material: [wheat], size: medium}
  needs: [make spaghetti for dinner, a quick meal, something filling tonight, cook for the family, make mac and cheese, cook a quick dinner, make pasta salad]
  synonyms: [spaghetti, penne, packet of pasta]
  graspable: true
- label: flour bag
  category: food
  attributes: {colour: [white], material: [paper], size: medium}
  needs: [bake a cake, make pancakes, thicken the gravy, make bread dough, bake cookies, make pizza dough, coat the chicken]
  synonyms: [flour, bag of flour]
  graspable: true
- label: sugar bag
  category: food
  attributes: {colour: [white], material: [paper], size: medium}
  needs: [sweeten my coffee, bake a cake, the recipe needs sugar, make jam, sweeten my tea, make the cookies, sweeten the whipped cream]
  synonyms: [sugar, bag of sugar]
  graspable: true
- label: sugar bowl
  category: tableware
  attributes: {colour: [white], material: [ceramic], size: small}
  needs: [my tea isn't sweet enough, sweeten my coffee, sprinkle on the cereal, a spoonful for the porridge, sugar for my tea, sweeten my drink]
  synonyms: [sugar pot]
  hazards: [fragile]
  graspable: true
- label: salt shaker
  category: food
  attributes: {colour: [white, clear, silver], material: [glass, ceramic], size: small}
  needs: [my food is bland, season the chips, it needs more salt, season my eggs, add flavour to the soup, this needs salt, my chips need seasoning, pass the salt, it tastes bland]
  synonyms: [salt, salt cellar]
  graspable: true
- label: pepper shaker
  category: food
  attributes: {colour: [black, clear, silver], material: [glass, ceramic], size: small}
  needs: [season my steak, add a little spice, my soup needs pepper, season my eggs, give it a kick, my soup needs a bit of pepper, season the pasta, pass the pepper]
  synonyms: [pepper, pepper grinder, pepper mill]
  graspable: true
- label: ketchup bottle
  category: food
  attributes: {colour: [red], material: [plastic], size: small}
  needs: [something for my fries, sauce for my burger, my hot dog needs sauce, dip my nuggets, something to go with the eggs, something for my sausages, dip for the chips]
  synonyms: [ketchup, tomato sauce]
  graspable: true
- label: mustard bottle
  category: food
  attributes: {colour: [yellow], material: [plastic], size: small}
  needs: [something for my hot dog, spice up the sandwich, make a salad dressing, a dip for the pretzels]
  synonyms: [mustard]
  graspable: true
- label: mayonnaise jar
  category: food
  attributes: {colour: [white], material: [glass, plastic], size: small}
  needs: [spread on my sandwich, make potato salad, dip for my fries, make coleslaw]
  synonyms: [mayo, mayonnaise]
  graspable: true
- label: hot sauce
  category: food
  attributes: {colour: [red, orange], material: [glass], size: small}
  needs: [I want it spicier, my tacos need a kick, this is too bland, spice up my eggs]
  synonyms: [chilli sauce, sriracha, tabasco]
  graspable: true
- label: soy sauce
  category: food
  attributes: {colour: [black, red], material: [glass, plastic], size: small}
  needs: [dip for my sushi, season the stir fry, make a marinade, something salty for the noodles, season the noodles, dip the dumplings]
  synonyms: [soya sauce]
  graspable: true
- label: olive oil
  category: food
  attributes: {colour: [green, gold], material: [glass], size: medium}
  needs: [fry the vegetables, make a salad dressing, grease the pan, drizzle over the pasta, dip my bread, roast the potatoes, the pan is dry]
  synonyms: [cooking oil, oil, bottle of oil]
  hazards: [fragile]
  graspable: true
- label: vinegar
  category: food
  attributes: {colour: [clear, brown], material: [glass, plastic], size: medium}
  needs: [something for my chips, make a salad dressing, clean the windows naturally, descale the kettle, pickle some vegetables]
  synonyms: [bottle of vinegar, white vinegar]
  graspable: true
- label: honey jar
  category: food
  attributes: {colour: [gold, amber], material: [glass], size: small}
  needs: [soothe my sore throat, sweeten my tea, spread on my toast, drizzle on the porridge, I've got a cough, my throat is sore, sweeten my porridge, a cough remedy]
  synonyms: [honey, pot of honey]
  hazards: [fragile]
  graspable: true
- label: jam jar
  category: food
  attributes: {colour: [red, purple], material: [glass], size: small}
  needs: [something sweet on my toast, make a jam sandwich, filling for the sponge cake, spread on the scones, something for my scones, a sweet spread]
  synonyms: [jam, jelly, preserves]
  hazards: [fragile]
  graspable: true
- label: peanut butter
  category: food
  attributes: {colour: [brown], material: [glass, plastic], size: small}
  needs: [make a sandwich, spread on my toast, protein after the gym, a dip for apple slices, bake peanut cookies, something to dip my celery in, a protein snack]
  synonyms: [jar of peanut butter, pb]
  graspable: true
- label: nutella
  category: food
  attributes: {colour: [brown], material: [glass], size: small}
  needs: [something chocolatey on my toast, fill the crepes, a sweet spread, I'm craving chocolate, something sweet for my pancakes, a chocolate fix]
  synonyms: [chocolate spread, hazelnut spread]
  graspable: true
- label: butter
  category: food
  attributes: {colour: [yellow, gold], material: [foil, paper], size: small}
  needs: [spread on my toast, bake a cake, fry the eggs, melt on the corn, make the mash creamy, make the toast buttery, grease the cake tin]
  synonyms: [stick of butter, block of butter, pat of butter]
  graspable: true
- label: cheese
  category: food
  attributes: {colour: [yellow, white, orange], material: [dairy], size: small}
  needs: [make a cheese sandwich, top the pasta, a snack with crackers, melt on the toast, something for the pizza, something for my crackers, a cheese toastie]
  synonyms: [block of cheese, cheddar]
  graspable: true
- label: yogurt
  category: food
  attributes: {colour: [white, pink], material: [plastic], size: small}
  needs: [a light breakfast, something cool for my upset stomach, a healthy snack, something creamy for the granola, a probiotic for my gut, something cold and creamy, something light for breakfast]
  synonyms: [yoghurt, yogurt pot, yogurt cup]
  graspable: true
- label: egg carton
  category: food
  attributes: {colour: [grey, beige, white], material: [cardboard], size: medium}
  needs: [make an omelette, bake a cake, I want scrambled eggs, protein for breakfast, the recipe needs two eggs, make pancakes, boil an egg for breakfast]
  synonyms: [eggs, box of eggs, egg box]
  hazards: [fragile]
  graspable: true
- label: canned soup
  category: food
  attributes: {colour: [red, white], material: [metal], size: small}
  needs: [something warm when I'm sick, a quick lunch, I'm cold and hungry, comfort food, dinner with no effort, I've got the flu and want soup, something warm and easy]
  synonyms: [soup can, tin of soup, soup]
  graspable: true
- label: canned beans
  category: food
  attributes: {colour: [blue, silver, orange], material: [metal], size: small}
  needs: [beans on toast, add protein to the chilli, a quick dinner, something for the camping trip, a quick lunch, beans for breakfast]
  synonyms: [tin of beans, baked beans, can of beans, beans]
  graspable: true
- label: tuna can
  category: food
  attributes: {colour: [blue, silver], material: [metal], size: small}
  needs: [make a tuna sandwich, protein for the salad, a quick lunch, make tuna pasta, protein for my lunch, something for the cat as a treat]
  synonyms: [tin of tuna, canned tuna, tuna]
  graspable: true
- label: instant noodles
  category: food
  attributes: {colour: [red, yellow, white], material: [plastic, paper], size: small}
  needs: [a quick hot meal, a late night snack, dinner in five minutes, something cheap to eat, I'm cold and hungry, something hot to eat quickly, I'm too tired to cook]
  synonyms: [cup noodles, pot noodle, ramen, noodles]
  graspable: true
- label: sandwich
  category: food
  attributes: {colour: [beige, brown], material: [bread], size: small}
  needs: [I'm starving, a quick lunch, something to eat on the go, food for the picnic, I missed lunch, lunch on the go, something to eat at my desk]
  synonyms: [sarnie, sub]
  graspable: true
- label: pizza box
  category: food
  attributes: {colour: [white, brown], material: [cardboard], size: large}
  needs: [dinner for movie night, feed the whole group, leftover pizza, I want a slice, I want pizza, dinner is pizza]
  synonyms: [pizza]
  graspable: false
- label: lunch box
  category: kitchenware
  attributes: {colour: [blue, red, green, pink], material: [plastic, metal], size: medium}
  needs: [pack lunch for school, take food to work, keep my sandwich from squashing, lunch for the school trip, pack my lunch, take lunch to school]
  synonyms: [lunchbox, lunch pail, snack box]
  graspable: true
- label: spice jar
  category: food
  attributes: {colour: [red, brown, green], material: [glass], size: small}
  needs: [season the curry, add flavour to the dish, the recipe needs cumin, sprinkle cinnamon on the porridge, the curry needs more heat, add some flavour]
  synonyms: [spices, seasoning, cinnamon, paprika]
  graspable: true
- label: tea bags
  category: food
  attributes: {colour: [green, red, yellow], material: [paper, cardboard], size: small}
  needs: [make a cup of tea, something warm to calm down, I need a brew, soothe my throat, make iced tea, I fancy a cup of tea, I want a hot drink, something calming before bed]
  synonyms: [tea, box of tea, teabags]
  graspable: true
- label: coffee beans
  category: food
  attributes: {colour: [brown, black], material: [paper, foil], size: medium}
  needs: [I need caffeine, make fresh coffee, grind for the espresso, I can't wake up, refill the coffee machine, I need a coffee, I'm so tired, I need a pick me up]
  synonyms: [coffee, bag of coffee, ground coffee]
  graspable: true
- label: ice cream
  category: food
  attributes: {colour: [white, brown, pink], material: [cardboard, plastic], size: medium}
  needs: [something cold on a hot day, a dessert, cheer me up after a bad day, soothe my throat after the tonsils, a treat for the kids, it's really hot today, a cold treat after dinner]
  synonyms: [tub of ice cream, ice-cream]
  graspable: true
- label: baby food jar
  category: baby care
  attributes: {colour: [orange, green, clear], material: [glass], size: small}
  needs: [the baby is hungry, lunch for the toddler, time for the baby's puree, feed the little one, the baby's lunch]
  synonyms: [baby food, puree]
  hazards: [fragile]
  graspable: true
- label: pet food
  category: pet supply
  attributes: {colour: [brown, red, green], material: [metal, plastic], size: medium}
  needs: [the cat is hungry, feed the dog, it's the dog's dinner time, the cat keeps meowing at the bowl, feed the cat, the dog is hungry]
  synonyms: [dog food, cat food, kibble, tin of cat food]
  graspable: true
- label: hot dog
  category: food
  attributes: {colour: [brown, red, yellow], material: [bread, meat], size: small}
  needs: [a quick bite at the match, I'm starving, something from the barbecue, a snack with mustard]
  synonyms: [frankfurter, sausage in a bun, wiener]
  graspable: true
- label: burger
  category: food
  attributes: {colour: [brown, beige], material: [bread, meat], size: small}
  needs: [I'm really hungry, something filling for lunch, fast food for dinner, a treat after the game]
  synonyms: [hamburger, cheeseburger, veggie burger]
  graspable: true
- label: pizza slice
  category: food
  attributes: {colour: [red, yellow], material: [dough, cheese], size: small}
  needs: [a slice of pizza, I'm hungry and want something cheesy, leftover pizza for lunch, a quick snack]
  synonyms: [slice of pizza]
  graspable: true
- label: sushi
  category: food
  attributes: {colour: [white, pink, black], material: [rice, fish], size: small}
  needs: [a light lunch, I fancy something japanese, something healthy to eat, dinner from the takeaway]
  synonyms: [sushi box, maki rolls, nigiri]
  graspable: true
- label: takeaway salad
  category: food
  attributes: {colour: [green], material: [plastic, vegetables], size: medium}
  needs: [something healthy for lunch, I'm on a diet, a light meal, get my greens in]
  synonyms: [salad, salad box, bowl of salad]
  graspable: true
- label: kiwi
  category: food
  attributes: {colour: [brown, green], material: [fruit], size: small}
  needs: [some vitamin c, a little fruit snack, something tangy to eat, fruit for the kids]
  synonyms: [kiwi fruit, kiwifruit]
  graspable: true
- label: pineapple
  category: food
  attributes: {colour: [yellow, brown, green], material: [fruit], size: large}
  needs: [something tropical, fruit for the party, slice it for pudding, topping for the pizza]
  synonyms: []
  hazards: [sharp]
  graspable: false
- label: plum
  category: food
  attributes: {colour: [purple, red], material: [fruit], size: small}
  needs: [a juicy piece of fruit, something sweet and light, fruit for my lunchbox, I'm a bit constipated, something sweet and juicy, I fancy something fresh]
  synonyms: [fruit]
  graspable: true
- label: cherries
  category: food
  attributes: {colour: [red, dark red], material: [fruit], size: small}
  needs: [a summer snack, something sweet to nibble, top the cake, fruit to share]
  synonyms: [bag of cherries, cherry]
  hazards: [choking_risk]
  graspable: true
- label: blueberries
  category: food
  attributes: {colour: [blue, purple], material: [fruit], size: small}
  needs: [berries for my porridge, make blueberry pancakes, a healthy snack, add to my yoghurt]
  synonyms: [punnet of blueberries, berries]
  hazards: [choking_risk]
  graspable: true
- label: raisins
  category: food
  attributes: {colour: [brown, purple], material: [dried fruit], size: small}
  needs: [a small snack for the kids, add to the porridge, bake some scones, a healthy sweet snack]
  synonyms: [box of raisins, sultanas, dried fruit]
  hazards: [choking_risk]
  graspable: true
- label: olives
  category: food
  attributes: {colour: [green, black], material: [glass, fruit], size: small}
  needs: [nibbles with drinks, top the pizza, add to the salad, something salty for the antipasti]
  synonyms: [jar of olives]
  graspable: true
- label: pickles
  category: food
  attributes: {colour: [green], material: [glass], size: small}
  needs: [something for my burger, a tangy snack, add to the cheese sandwich, I'm craving something sour]
  synonyms: [gherkins, jar of pickles, dill pickles]
  hazards: [fragile]
  graspable: true
- label: hummus
  category: food
  attributes: {colour: [beige], material: [plastic], size: small}
  needs: [something to dip my carrots in, a healthy dip, spread in my wrap, snack with pitta bread, something for my pitta, a healthy snack with veg sticks]
  synonyms: [houmous, hummus pot, dip]
  graspable: true
- label: cream cheese
  category: food
  attributes: {colour: [white, silver], material: [plastic, foil], size: small}
  needs: [spread on my bagel, make a cheesecake, something creamy on crackers, ice the carrot cake]
  synonyms: [philadelphia, soft cheese]
  graspable: true
- label: tortilla wraps
  category: food
  attributes: {colour: [white, beige], material: [plastic, wheat], size: medium}
  needs: [make burritos, a quick wrap for lunch, make fajitas tonight, make quesadillas]
  synonyms: [wraps, tortillas, flatbreads]
  graspable: true
- label: maple syrup
  category: food
  attributes: {colour: [amber], material: [glass, plastic], size: small}
  needs: [something for my pancakes, sweeten the porridge, drizzle over the waffles, glaze the bacon]
  synonyms: [syrup, pancake syrup]
  graspable: true
- label: baking powder
  category: food
  attributes: {colour: [white, red], material: [cardboard, metal], size: small}
  needs: [make the cake rise, bake fluffy pancakes, the scone recipe needs it, my muffins came out flat]
  synonyms: [bicarbonate of soda, baking soda, raising agent]
  graspable: true
- label: cocoa powder
  category: food
  attributes: {colour: [brown], material: [cardboard, metal], size: small}
  needs: [make hot chocolate, bake chocolate brownies, dust the tiramisu, a warm drink before bed]
  synonyms: [hot chocolate powder, drinking chocolate, cocoa]
  graspable: true
- label: chewing gum
  category: food
  attributes: {colour: [white, green, blue], material: [plastic, foil], size: small}
  needs: [freshen my breath, my ears pop on the plane, keep my mouth busy, I had garlic for lunch]
  synonyms: [gum, bubble gum, pack of gum]
  hazards: [choking_risk]
  graspable: true
- label: mints
  category: food
  attributes: {colour: [white], material: [plastic, metal], size: small}
  needs: [my breath smells of coffee, freshen up before the meeting, settle my stomach, something minty]
  synonyms: [breath mints, peppermints, tic tacs, polos]
  hazards: [choking_risk]
  graspable: true
- label: gummy bears
  category: food
  attributes: {colour: [multicoloured], material: [gelatin, sugar], size: small}
  needs: [a sweet treat, something chewy, sweets for the cinema, reward the kids]
  synonyms: [jelly sweets, gummies, jelly babies, haribo]
  hazards: [choking_risk]
  graspable: true
- label: rice cakes
  category: food
  attributes: {colour: [white, beige], material: [rice, plastic], size: small}
  needs: [a light crunchy snack, something low calorie, top with peanut butter, a snack for the toddler]
  synonyms: [rice crackers, puffed rice cakes]
  graspable: true
- label: sausages
  category: food
  attributes: {colour: [pink, brown], material: [meat, plastic], size: small}
  needs: [cook breakfast, throw on the barbecue, make toad in the hole, make sausage rolls]
  synonyms: [pack of sausages, bangers, sausage]
  graspable: true
- label: ham
  category: food
  attributes: {colour: [pink], material: [meat, plastic], size: small}
  needs: [make a ham sandwich, top the pizza, a cold lunch, something for the omelette]
  synonyms: [sliced ham, cold cuts, deli meat]
  graspable: true
- label: tofu
  category: food
  attributes: {colour: [white], material: [soy, plastic], size: small}
  needs: [protein for the vegan stir fry, a meat free dinner, make a curry without meat, something for the miso soup]
  synonyms: [bean curd, block of tofu]
  graspable: true
- label: biscuit tin
  category: food
  attributes: {colour: [red, blue, multicoloured], material: [metal], size: medium}
  needs: [something to go with the tea, a biscuit for the guests, I fancy a treat, where are the biscuits, a biscuit with my tea, where are the cookies]
  synonyms: [cookie jar, cookie tin, biscuit barrel]
  graspable: true
- label: sugar cubes
  category: food
  attributes: {colour: [white, brown], material: [sugar, cardboard], size: small}
  needs: [sweeten my coffee, one lump or two, a treat for the horse, sweeten the tea for guests]
  synonyms: [sugar lumps]
  graspable: true
- label: sweetener
  category: food
  attributes: {colour: [white, blue, pink], material: [plastic], size: small}
  needs: [sweeten my tea without sugar, I'm diabetic and want my coffee sweet, I'm cutting down on sugar, a low calorie sweetener]
  synonyms: [artificial sweetener, canderel, sweetener tablets, stevia]
  graspable: true
- label: salad dressing
  category: food
  attributes: {colour: [white, orange, clear], material: [glass, plastic], size: small}
  needs: [the salad is too dry, dress the leaves, something for the coleslaw, a dip for the veg]
  synonyms: [dressing, vinaigrette, ranch]
  graspable: true
- label: bbq sauce
  category: food
  attributes: {colour: [brown, red], material: [plastic, glass], size: small}
  needs: [marinate the ribs, sauce for the burgers, dip for the chicken wings, glaze the pulled pork]
  synonyms: [barbecue sauce, brown sauce]
  graspable: true
- label: coconut
  category: food
  attributes: {colour: [brown], material: [fruit], size: medium}
  needs: [something tropical, fresh coconut for the curry, make a pina colada, a fun fruit to crack open]
  synonyms: [whole coconut]
  hazards: [heavy]
  graspable: true
- label: pumpkin
  category: food
  attributes: {colour: [orange], material: [vegetable], size: large}
  needs: [carve a jack o'lantern, make pumpkin soup, halloween decorations, bake a pumpkin pie, something orange for the autumn table, a big vegetable to carve with the kids]
  synonyms: [squash, butternut squash]
  hazards: [heavy]
  graspable: false
- label: celery
  category: food
  attributes: {colour: [green], material: [vegetable], size: medium}
  needs: [a crunchy low calorie snack, start the soup base, dip into peanut butter, add to the bolognese]
  synonyms: [celery sticks, stick of celery]
  graspable: true
- label: spinach
  category: food
  attributes: {colour: [green], material: [vegetable, plastic bag], size: small}
  needs: [add some greens to the pasta, a healthy smoothie, I need more iron, wilt into the curry]
  synonyms: [bag of spinach, salad leaves, baby spinach]
  graspable: true
- label: cabbage
  category: food
  attributes: {colour: [green, purple], material: [vegetable], size: medium}
  needs: [make coleslaw, cook some greens, make sauerkraut, a side for the sausages]
  synonyms: [red cabbage, savoy cabbage]
  graspable: true
- label: cauliflower
  category: food
  attributes: {colour: [white], material: [vegetable], size: medium}
  needs: [make cauliflower cheese, roast some veg, a low carb rice swap, add to the curry]
  synonyms: [cauli]
  graspable: true
- label: zucchini
  category: food
  attributes: {colour: [green, yellow], material: [vegetable], size: small}
  needs: [make ratatouille, grill some vegetables, spiralise some veg noodles, add veg to the pasta]
  synonyms: [courgette]
  graspable: true
- label: eggplant
  category: food
  attributes: {colour: [purple], material: [vegetable], size: medium}
  needs: [make moussaka, grill some veg, a curry with vegetables, make baba ganoush]
  synonyms: [aubergine, brinjal]
  graspable: true
- label: frozen peas
  category: food
  attributes: {colour: [green], material: [plastic], size: small}
  needs: [a quick vegetable with dinner, I've bumped my knee and need something cold, add to the fried rice, the kids need some greens]
  synonyms: [peas, bag of peas, frozen vegetables]
  graspable: true
- label: ginger
  category: food
  attributes: {colour: [beige, brown], material: [root], size: small}
  needs: [I feel nauseous, add spice to the stir fry, make ginger tea, settle my queasy stomach]
  synonyms: [ginger root, fresh ginger]
  graspable: true
- label: chili pepper
  category: food
  attributes: {colour: [red, green], material: [vegetable], size: small}
  needs: [make it spicy, heat up the curry, add a kick to the salsa, I love hot food]
  synonyms: [chilli, chillies, chili, jalapeno]
  graspable: true
- label: raw chicken
  category: food
  attributes: {colour: [pink, white], material: [meat, plastic], size: medium}
  needs: [make a roast dinner, cook a chicken curry, grill something for the barbecue, protein for dinner]
  synonyms: [chicken, chicken breast, chicken thighs, pack of chicken]
  graspable: true
- label: steak
  category: food
  attributes: {colour: [red], material: [meat, plastic], size: small}
  needs: [a special dinner, grill something on the barbecue, I'm craving red meat, a treat for date night]
  synonyms: [beef steak, sirloin, ribeye]
  graspable: true
- label: bacon
  category: food
  attributes: {colour: [pink, red], material: [meat, plastic], size: small}
  needs: [a full english breakfast, make a bacon sandwich, top the burger, I'm hungover and want a fry up]
  synonyms: [rashers, streaky bacon, pack of bacon]
  graspable: true
- label: salmon
  category: food
  attributes: {colour: [pink, orange], material: [fish, plastic], size: small}
  needs: [a healthy dinner, omega three for my brain, cook some fish, make a salmon salad, something for the grill tonight, a light protein for dinner]
  synonyms: [salmon fillet, fish, smoked salmon]
  graspable: true
- label: prawns
  category: food
  attributes: {colour: [pink, grey], material: [seafood, plastic], size: small}
  needs: [make a prawn stir fry, a prawn cocktail starter, add to the paella, something for the seafood pasta]
  synonyms: [shrimp, king prawns]
  graspable: true
