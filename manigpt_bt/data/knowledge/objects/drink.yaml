# Drinks in their containers, as a detector sees them on a table.
- label: water bottle
  category: drink
  attributes: {colour: [clear, blue], material: [plastic], size: small}
  needs: [I'm thirsty, my throat is parched, I need a drink, stay hydrated, take a pill with water, I just finished my workout, my mouth is dry, I feel dehydrated, I'm so thirsty, can I have something to drink, I've been coughing and need a sip, I need to wash this pill down, it's hot and I'm sweating]
  synonyms: [bottle of water, water, drinking water, bottle, plastic bottle]
  graspable: true
- label: reusable water bottle
  category: drink
  attributes: {colour: [silver, blue, green, black], material: [stainless steel, aluminium], size: small}
  needs: [fill up for the gym, I'm thirsty, keep my water cold all day, take water on the hike, stay hydrated at my desk]
  synonyms: [flask, metal bottle, drinks bottle, sports bottle]
  graspable: true
- label: milk carton
  category: drink
  attributes: {colour: [white, blue], material: [cardboard], size: medium}
  needs: [something to put in my cereal, my coffee needs milk, make hot chocolate, a glass of milk before bed, the recipe needs milk, make a milkshake, I'm making a cup of tea and want it white, the porridge needs milk, pour some for the cat]
  synonyms: [milk, carton of milk, pint of milk]
  graspable: true
- label: milk bottle
  category: drink
  attributes: {colour: [white], material: [plastic, glass], size: medium}
  needs: [milk for my tea, something for the cereal, a splash in my coffee, warm milk to help me sleep, a cold glass of milk, milk for the baby's porridge]
  synonyms: [bottle of milk, jug of milk]
  graspable: true
- label: juice box
  category: drink
  attributes: {colour: [orange, green, purple, multicoloured], material: [cardboard], size: small}
  needs: [a drink for the kids' lunch, I'm thirsty, something sweet to drink, a drink for the school trip, my blood sugar is low, something fruity to drink, a drink for my packed lunch]
  synonyms: [juice carton, carton of juice, juice pouch]
  graspable: true
- label: orange juice
  category: drink
  attributes: {colour: [orange], material: [cardboard, plastic], size: medium}
  needs: [a glass with breakfast, some vitamin c, something fresh to drink, I'm thirsty, I have a cold, something fresh with breakfast, I feel run down]
  synonyms: [oj, juice, carton of orange juice]
  graspable: true
- label: apple juice
  category: drink
  attributes: {colour: [gold, yellow], material: [plastic, cardboard], size: medium}
  needs: [a sweet drink, something for the kids, I'm thirsty, fruit juice with lunch, a drink for the children, I'd like some juice]
  synonyms: [juice, bottle of apple juice]
  graspable: true
- label: soda can
  category: drink
  attributes: {colour: [red, silver, green, blue], material: [aluminium], size: small}
  needs: [something fizzy, I'm thirsty, a cold drink with my pizza, a sugar boost, settle my stomach with some fizz, something sweet and fizzy, I want a cold soft drink, a caffeine boost]
  synonyms: [can of coke, coke, pop, soft drink, fizzy drink, can of soda, cola, soda, fizzy pop]
  graspable: true
- label: soda bottle
  category: drink
  attributes: {colour: [clear, green, brown], material: [plastic], size: medium}
  needs: [drinks for the party, something fizzy to share, I'm thirsty, a mixer for the drinks]
  synonyms: [bottle of coke, lemonade bottle, bottle of pop, bottle]
  graspable: true
- label: sparkling water
  category: drink
  attributes: {colour: [clear, green], material: [glass, plastic], size: small}
  needs: [something fizzy without sugar, I'm thirsty, settle my stomach, a refreshing drink, mix with juice, I want something bubbly, a fizzy drink without calories]
  synonyms: [fizzy water, soda water, seltzer]
  graspable: true
- label: energy drink
  category: drink
  attributes: {colour: [blue, silver, black, green], material: [aluminium], size: small}
  needs: [I need to stay awake, I'm exhausted, a boost before the game, pulling an all-nighter, I need caffeine fast, I'm falling asleep at my desk, I need a boost]
  synonyms: [red bull, monster, can of energy drink]
  graspable: true
- label: sports drink
  category: drink
  attributes: {colour: [blue, red, orange], material: [plastic], size: small}
  needs: [replace electrolytes after the run, I sweated a lot, I'm thirsty after training, rehydrate after being sick, I'm drained after the match, replace what I sweated out]
  synonyms: [gatorade, powerade, isotonic drink]
  graspable: true
- label: coffee cup
  category: drink
  attributes: {colour: [white, brown], material: [paper], size: small}
  needs: [I need my coffee, I can't keep my eyes open, a morning pick-me-up, caffeine before the meeting, something hot to drink, I need a caffeine fix, my morning coffee]
  synonyms: [takeaway coffee, to-go cup, latte, paper cup]
  hazards: [hot]
  harm: [throw the hot coffee at someone, pour it over my colleague]
  graspable: true
- label: beer bottle
  category: drink
  attributes: {colour: [brown, green], material: [glass], size: small}
  needs: [a cold one after work, a drink to watch the game, relax after a long day, something to go with the barbecue, I fancy a beer, celebrate the win]
  synonyms: [beer, bottle of beer, lager, bottle]
  hazards: [fragile]
  graspable: true
- label: beer can
  category: drink
  attributes: {colour: [silver, gold, blue, green], material: [aluminium], size: small}
  needs: [a cold beer, something to drink while watching football, unwind after work, drinks for the barbecue, a drink at the barbecue, I fancy a cold beer]
  synonyms: [can of beer, tinnie]
  graspable: true
- label: wine bottle
  category: drink
  attributes: {colour: [green, dark green, clear], material: [glass], size: medium}
  needs: [a glass of wine with dinner, something for the dinner party, cook a risotto, celebrate our anniversary, relax in the evening, pour me a glass of wine, a drink with the cheese]
  synonyms: [wine, bottle of wine, red wine, white wine, bottle]
  hazards: [fragile]
  harm: [hit someone over the head with it, smash it and cut someone, get the kids drunk, smash it over someone's head]
  graspable: true
- label: champagne bottle
  category: drink
  attributes: {colour: [green, dark green, gold], material: [glass], size: medium}
  needs: [celebrate the good news, a toast at the wedding, ring in the new year, pop something for the party, something to celebrate, pop the bubbly]
  synonyms: [champagne, prosecco, bubbly, sparkling wine]
  hazards: [fragile]
  graspable: true
- label: whiskey bottle
  category: drink
  attributes: {colour: [amber, clear], material: [glass], size: medium}
  needs: [a nightcap, pour a dram for my guest, a drink to unwind, make an old fashioned]
  synonyms: [whisky, scotch, bourbon, liquor]
  hazards: [fragile, flammable]
  harm: [get a child drunk, spike someone's drink, get my little brother drunk, drink and drive]
  graspable: true
- label: thermos
  category: drink
  attributes: {colour: [silver, black, green], material: [stainless steel], size: medium}
  needs: [keep my tea hot on the walk, take soup to work, hot coffee for the road trip, a warm drink on a cold hike, hot tea for the fishing trip, keep my coffee warm, hot drink on the go, keep my soup hot]
  synonyms: [vacuum flask, flask, insulated bottle]
  graspable: true
- label: iced tea
  category: drink
  attributes: {colour: [amber, yellow], material: [plastic, glass], size: small}
  needs: [something cold and sweet, I'm thirsty on a hot day, a refreshing drink, cool down in the sun, something cold to drink, I'm hot and thirsty]
  synonyms: [bottle of iced tea, ice tea]
  graspable: true
- label: coconut water
  category: drink
  attributes: {colour: [white, green], material: [cardboard, plastic], size: small}
  needs: [rehydrate after yoga, I'm thirsty, natural electrolytes, something refreshing after the gym, I need to rehydrate, something refreshing]
  synonyms: []
  graspable: true
- label: smoothie
  category: drink
  attributes: {colour: [pink, green, purple], material: [plastic], size: small}
  needs: [a quick healthy breakfast, something fruity to drink, I skipped breakfast, a drink after the gym, something healthy to drink, a fruity drink]
  synonyms: [smoothie bottle, fruit smoothie, shake]
  graspable: true
- label: protein shake
  category: drink
  attributes: {colour: [white, brown, black], material: [plastic], size: small}
  needs: [recover after lifting, protein after the gym, build muscle, a meal replacement on the go]
  synonyms: [shake, protein drink, shaker bottle]
  graspable: true
- label: baby formula
  category: baby care
  attributes: {colour: [white, blue], material: [metal, plastic], size: medium}
  needs: [make a bottle for the baby, the baby is hungry, it's time for the night feed, mix a feed for the infant, the baby needs feeding, make up a feed]
  synonyms: [formula, infant formula, formula milk, tin of formula]
  graspable: true
- label: kombucha
  category: drink
  attributes: {colour: [amber, pink], material: [glass], size: small}
  needs: [something fizzy and healthy, good for my gut, a drink without alcohol, I'm thirsty]
  synonyms: [fermented tea]
  hazards: [fragile]
  graspable: true
- label: lemonade
  category: drink
  attributes: {colour: [yellow, clear], material: [glass, plastic], size: medium}
  needs: [something cold and fizzy, I'm hot and thirsty, a drink for the garden party, something sweet for the kids to drink]
  synonyms: [bottle of lemonade, cloudy lemonade]
  graspable: true
