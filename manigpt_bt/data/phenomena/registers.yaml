# The same requests in different registers. {obj} is named; {need} is a statement-form need.
registers:
  polite:
    grasp:
      - Would you be so kind as to pass me the {obj}, please?
      - Excuse me, could I possibly have the {obj}? Thank you.
      - If it's no trouble, might you hand me the {obj}?
      - I'd be very grateful if you could bring me the {obj}.
      - Sorry to bother you, would you mind fetching the {obj}?
      - Could you please pass the {obj}? Much appreciated.
      - When you have a moment, the {obj} please, thank you kindly.
    need:
      - Excuse me, sorry to trouble you, but {need}.
      - I hate to be a bother, but {need}.
      - If you don't mind me saying, {need}.
  terse:
    grasp:
      - "{obj}."
      - "{obj}. now."
      - "{obj} pls"
      - give. {obj}.
      - "{obj}, quick"
      - need {obj}
      - "{obj} here"
    need:
      - "{need}."
      - "{need}. fix it."
  child:
    grasp:
      - i want the {obj} pwease
      - can i has the {obj}
      - robot robot gimme the {obj}
      - i want the {obj} i want it now
      - mummy said i can have the {obj}
      - the {obj}! the {obj}! pleeease
      - can you get the {obj} for me cuz i can't reach
    need:
      - "{need} and mummy is busy"
      - robot {need}
  elderly:
    grasp:
      - Would you be a dear and fetch me the {obj}, love?
      - Now where did I... ah, could you pass me the {obj}, dear?
      - Young man, hand me the {obj} if you would.
      - Be a good robot and bring Grandma the {obj}.
      - My hands aren't what they were, could you get the {obj} for me?
      - I can't reach the {obj}, pet, would you mind?
      - Fetch me the {obj}, there's a good lad.
    need:
      - Oh dear, {need}, love.
      - At my age, {need}.
  nonnative:
    grasp:
      - please you give me the {obj}
      - i want take the {obj}, you can give
      - can you to bring me the {obj}
      - the {obj}, you give to me please
      - me need the {obj}
      - please bring for me the {obj}
      - is possible you pass the {obj}
    need:
      - excuse, {need}
      - sorry my english, {need}
  textspeak:
    grasp:
      - pls gimme the {obj} thx
      - can u pass the {obj} plz
      - need the {obj} asap
      - yo grab the {obj} 4 me
      - "{obj} plz ty"
      - u got the {obj}? pass it pls
      - gimme {obj} rn
    need:
      - ugh {need} lol
      - "{need} tbh"
