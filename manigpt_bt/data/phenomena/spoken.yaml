# Speech as transcribed: fillers, restarts, self-corrections, run-ons; lowercase, no punctuation.
# {wrong} is another object in view that the speaker corrects away from; {obj} is the one wanted.
fillers: [um, uh, erm, like, hmm, so, ok so, right, you know, well, ah]
plain:
  - "{f} can you {f} get me the {obj}"
  - "{f} the {obj} the {obj} please"
  - can you can you pass the {obj}
  - "{f} i need i need the {obj}"
  - "{f} so could you grab the {obj} for me yeah"
  - "could you {f} pass me the {obj} {f}"
  - get me the uh what's it called the {obj}
  - "the thing the {obj} can i have it"
  - "{f} yeah so i was gonna ask can you bring the {obj} over"
  - "{f} hand me the {obj} thanks"
  - "ok so uh the {obj} yeah that"
  - "{f} gimme the {obj}"
  - "can i have the {f} the {obj}"
  - "i want the the {obj}"
  - "{f} pass me pass me the {obj} please"
  - "so yeah the {obj} if you dont mind"
correction:
  - the {wrong} no wait the {obj}
  - "{f} get me the {wrong} actually no the {obj}"
  - can you pass the {wrong} sorry i mean the {obj}
  - grab the {wrong} no no the {obj}
  - the {wrong} um scratch that the {obj}
  - i need the {wrong} oh wait no the {obj} sorry
  - "{f} bring me the {wrong} hang on not that the {obj}"
  - give me the {wrong} i mean the {obj}
  - pass me the {wrong} er rather the {obj}
  - the {wrong} or no actually the {obj} yeah the {obj}
  - get the {wrong} wait no i meant the {obj}
  - can you grab the {wrong} sorry my bad the {obj}
  - "{f} the {wrong} no the other thing the {obj}"
  - hand me the {wrong} oops i mean the {obj}
runon:
  - so im just sitting here and um yeah can you get the {obj} and then ill be fine
  - ok so i was thinking and like if you could pass the {obj} that would be great thanks
  - right so the thing is i need the {obj} for this and uh yeah
  - "{f} i was gonna do it myself but can you just grab the {obj} for me"
  - yeah so basically i need the {obj} thats all really
  - so um before i forget pass me the {obj} and yeah thats it
  - ok ok ok the {obj} please then i can get going
  - so like the {obj} can you get it i cant reach
