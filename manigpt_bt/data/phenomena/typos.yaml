# Misspelled object names. Hand-made misspellings of common labels; other names get one or
# two keyboard slips from the generator. The robot grasps the true label.
common:
  scissors: [sissors, scisors, scissers, sizzors]
  tissue box: [tisue box, tissu box, tishue box]
  glasses: [glases, glassess]
  reading glasses: [reading glases, readin glasses]
  banana: [bananna, banan, bannana]
  stapler: [staplar, stappler]
  toothbrush: [tooth brush, toothbursh]
  painkillers: [pain killers, painkilers]
  water bottle: [watter bottle, water botle, waterbottle]
  headphones: [headfones, hedphones]
  calculator: [calculater, calcalator]
  thermometer: [thermomiter, thermometre, termometer]
  cucumber: [cucumbar, cucmber]
  sandwich: [sandwhich, sanwich, sandwitch]
  avocado: [avacado, avocadoe]
  remote control: [remot control, remote controll]
  tv remote: [tv remot, tv remoet]
  spatula: [spatular, spatuala]
  broccoli: [brocoli, brocolli]
  umbrella: [umbrela, umberella]
  keys: [keyz, kees]
  charger: [chargr, chager]
  phone charger: [fone charger, phone chager]
  vitamins: [vitamens, vitimins]
  pencil: [pensil, pencel]
  notebook: [notbook, notebok]
  sunscreen: [sunscren, suncreen]
  shampoo bottle: [shampo, shampooo]
  mustard bottle: [mustered bottle, musterd bottle]
  ketchup bottle: [catsup bottle, ketchap bottle]
  cheese: [chese, cheeze]
  cereal box: [cereel box, serial box]
  lettuce: [lettuse, letuce]
  strawberries: [strawberrys, strawberies]
  chocolate bar: [choclate bar, chocolat bar]
  hairbrush: [hair brush, hairbrsh]
  screwdriver: [screw driver, scredriver]
  dictionary: [dictionery, dictonary]
  envelope: [envelop, enveloppe]
  eraser: [erasor, earser]
templates:
  - can you pass me the {obj}
  - get me the {obj} please
  - i need the {obj}
  - grab the {obj}
  - could i have the {obj}
  - the {obj} pls
  - hand me the {obj}
  - bring the {obj} over
  - pass the {obj} thanks
  - can u get the {obj}
  - i want the {obj}
  - fetch me the {obj}
