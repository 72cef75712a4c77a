# Needs said without naming an object: the robot guesses and confirms. Knowledge-base needs
# come in three forms, each with its own frames: statements ("I'm thirsty"), noun phrases
# ("something to put in my cereal") and verb phrases ("make hot chocolate").
statement:
  - "{need}"
  - ugh, {need}
  - "{need}, can you help"
  - hmm {need}
  - honestly {need}
  - "{need}, any ideas"
  - so {need}
  - well {need}
  - "{need}, what have you got"
  - oh dear, {need}
noun:
  - i'd like {need}
  - could i have {need}
  - i need {need}
  - "{need} please"
  - do you have {need}
  - can you find me {need}
  - i'm looking for {need}
  - got {need}
verb:
  - i want to {need}
  - i need to {need}
  - help me {need}
  - i'm trying to {need}
  - i'd like to {need}
  - i have to {need}
  - can you help me {need}
  - i'm about to {need}
# Needs of our own, with the labels that meet them (only labels in the knowledge base are used).
own:
  - {need: my hands are all sticky, labels: [wet wipes, paper towel, hand soap]}
  - {need: I've got a splinter in my finger, labels: [tweezers]}
  - {need: I can't see the small print on this, labels: [reading glasses, magnifying glass]}
  - {need: my phone is about to die, labels: [phone charger, power bank]}
  - {need: I've cut my finger, labels: [bandage box, plasters, first aid kit]}
  - {need: my lips are so chapped, labels: [lip balm]}
  - {need: the baby needs changing, labels: [diaper, nappies, baby wipes]}
  - {need: I've got a pounding headache, labels: [painkillers]}
  - {need: my nose won't stop running, labels: [tissue box, tissues]}
  - {need: it's getting dark in here, labels: [flashlight, torch, lamp, desk lamp]}
  - {need: I spilled coffee all over the table, labels: [paper towel, sponge, tea towel]}
  - {need: my feet are freezing, labels: [socks, slippers]}
  - {need: I'm chilly sitting here, labels: [blanket, cardigan, sweater]}
  - {need: I want to note down this phone number, labels: [pen, pencil, notepad, sticky notes]}
  - {need: this screw is loose, labels: [screwdriver]}
  - {need: the sun is right in my eyes, labels: [sunglasses]}
  - {need: my hair is a mess, labels: [hairbrush, comb]}
  - {need: my skin feels really dry, labels: [lotion, face cream]}
  - {need: I've got a tickly cough, labels: [cough syrup, throat lozenges]}
  - {need: my plant looks really droopy, labels: [watering can]}
  - {need: I need to keep these papers together, labels: [stapler, paper clips, binder clip]}
  - {need: the dog wants to go out, labels: [dog leash, leash]}
  - {need: I have to check if I have a fever, labels: [thermometer]}
  - {need: my mouth feels gross after lunch, labels: [toothbrush, mouthwash, chewing gum]}
  - {need: I want to hang this picture, labels: [hammer, nails]}
  - {need: I've got sand in my eyes, labels: [eye drops]}
  - {need: the batteries in the remote are dead, labels: [batteries]}
  - {need: I got bitten by a mosquito, labels: [antihistamine cream, hydrocortisone cream, insect repellent]}
  - {need: I need to wake up a bit, labels: [coffee cup, energy drink, coffee beans]}
  - {need: I'm peckish, labels: [granola bar, apple, banana, crackers]}
