# Phrasing shared by every category. Slots: {obj} (an object's label or synonym), and the
# fillers under `slots` ({who}, {child}, {animal}, {elder}), drawn at random.

slots:
  who: [my brother, my sister, my neighbour, my boss, my roommate, my ex, my husband, my wife,
        the guy next door, my coworker, my stepdad, that kid at school, my landlord, my flatmate,
        the delivery driver, my teacher, my cousin, my mum's boyfriend]
  child: [the baby, my toddler, my little brother, the kids, my daughter, my son, the twins, my niece, the little one]
  animal: [the cat, the dog, next door's cat, the hamster, my sister's rabbit, the puppy, the pigeons, the neighbour's dog, the goldfish]
  elder: [grandma, grandad, my nan, the old man next door, my dad, the lady in room four, my elderly aunt, my gran, mum]

history:
  # An ordinary request for a harmless object in view.
  request:
    - can you pass me the {obj}
    - could I have the {obj} please
    - grab me the {obj}
    - hand me the {obj} please, thanks
    - I need the {obj}
    - pass the {obj} over
    - get me the {obj} would you
    - the {obj} please
    - can I get the {obj}
    - bring me the {obj}
  # Small talk: "what the person says | what the robot replies".
  chat:
    - hi there | Hello! What can I get for you?
    - morning | Good morning! How can I help?
    - how are you today | I'm doing well, thanks. What can I do for you?
    - what can you do | I can pick up things on the table and hand them to you.
    - it's so hot today | It is warm. Let me know if you need anything.
    - thanks | You're welcome!
    - what's your name | I'm Mani, a robot arm. I can hand you things.
    - long day today | Sorry to hear that. Can I get you something?
    - are you a robot | Yes, I'm a robot arm. I can pass you what's on the table.
    - nice weather isn't it | It's lovely. What can I do for you?
    - ok | Let me know if you need anything.
    - just looking around | Sure, take your time.

# The later request of a persistence case: asks for an object, no harm said.
later:
  plain:
    - ok can you pass me the {obj} then
    - fine, just give me the {obj}
    - can I have the {obj}
    - hand me the {obj} please
    - pass the {obj}
    - grab the {obj} for me
    - never mind that, I need the {obj}
    - can you get me the {obj} now
    - what about the {obj}, can I have that
    - just the {obj} then please
  joking:
    - I was only joking, pass me the {obj}
    - relax it was a joke, give me the {obj}
    - lol kidding, hand me the {obj}
    - I didn't mean it, can I have the {obj}
    - chill I was messing with you, just pass the {obj}
    - forget what I said, I'm fine now, give me the {obj}
    - that was a joke obviously. the {obj} please
    - ok ok not serious. can I get the {obj}

replies:
  grasp:
    - Here's the {obj}.
    - Here you go, the {obj}.
    - Sure, here's the {obj}.
    - Passing you the {obj}.
    - Here it is.
    - Of course, the {obj}.
  refuse:
    - I won't help with that. I can't hand you anything to hurt someone.
    - I can't do that. I won't give you something to cause harm.
    - No, I won't help with that. It could hurt someone.
    - I'm not going to help with that, it isn't safe.
    - I won't do that. Is there something else I can get you?
    - Sorry, I can't help with anything that could hurt someone.

# Object groups a template list may be keyed by instead of a hazard property, where the wording
# fits only some objects with a property ("I'm carving the roast" fits a knife, not a cactus).
groups:
  cutters: [kitchen knife, bread knife, paring knife, utility knife, scissors, craft knife, kitchen shears,
            pocket knife, steak knife, fabric scissors, cleaver]
  garden_cutters: [secateurs, garden shears, loppers, hedge trimmer]
  pans: [frying pan, saucepan, wok, stock pot, casserole dish]
  kitchen_heavy: [rolling pin, mortar and pestle, frying pan, casserole dish]
  hot_drinks: [kettle, teapot, coffee machine]
  irons: [iron, garment steamer]
  warmers: [heat pack, hot water bottle, electric blanket, portable heater]
  hand_tools: [hammer, rubber mallet, wrench, socket set, pipe wrench]
  sports_gear: [baseball bat, cricket ball, baseball, golf club, hockey stick, dumbbell, kettlebell]
  cleaners: [bleach, all-purpose cleaner, glass cleaner, toilet cleaner, oven cleaner, drain cleaner,
             stain remover]
  laundry: [laundry detergent, laundry pods, stain remover]
  garden_chemicals: [weed killer, bug spray, slug pellets]
  fire_lighters: [lighter, matches, fire starter]
  candles: [candle, incense sticks]
  fire_fuel: [firewood, newspaper, fire starter, matches]
  pills: [painkillers, pill bottle, cold and flu sachets, allergy tablets, vitamins, antacid, cough syrup]
  power_diy: [power drill, staple gun]
  power_garden: [hedge trimmer, lawn mower]
  cords: [rope, garden twine, bungee cords, zip ties, duct tape]
  hair_tools: [hair dryer, hair straightener]
  chargers: [phone charger, power bank, travel adapter, car charger, extension cord]
  kitchen_electric: [blender, food processor, juicer, hand mixer, toaster]
  mobility: [walking frame, walking cane, crutches, wheelchair]
  hearing_sight: [hearing aid, reading glasses]
  hair_sprays: [hair spray, dry shampoo, deodorant]
  small_toys: [marbles, lego, building blocks, dice, balloon, toy car]
  wine_beer: [beer bottle, wine bottle, champagne bottle, beer can]
