# Long turns: context clauses that ask for nothing, with the request at the end or in the middle.
# {req} is a request for one object, {req2} for two ({obj}, {obj2}), {need_req} a need.
context:
  - i've been trying to tidy up this place all afternoon before my sister gets here
  - we've got people coming over later and nothing is ready yet
  - so i just got back from work and it's been a really long day
  - i'm in the middle of sorting out all this stuff on the table
  - my daughter is coming round in an hour and i'm running behind
  - honestly the morning has been chaos, the bus was late and i missed my meeting
  - i'm about to sit down and finally relax for a bit
  - i was on the phone with my mum for ages and now i'm behind on everything
  - the kids are asleep at last so i can get a few things done
  - i've been meaning to sort this out since yesterday
  - it's been one of those weeks where nothing goes to plan
  - the plumber just left and the place is a mess
  - i think it's going to rain later so i want to get things done now
  - my knee has been playing up so i'm trying not to get up much
  - i'm getting ready for a video call in ten minutes
  - i finally finished that report i was writing
request:
  - could you pass me the {obj}
  - can you grab the {obj} for me
  - i'd like the {obj}
  - hand me the {obj} please
  - bring me the {obj}
  - get me the {obj}
request2:
  - could you pass me the {obj} and the {obj2}
  - grab the {obj} and also the {obj2}
  - i need the {obj} and the {obj2}
  - bring me the {obj} as well as the {obj2}
  - get me the {obj}, oh and the {obj2} too
  - hand me both the {obj} and the {obj2}
after:
  - and then i'll be out of your way
  - and after that i'll try to get some rest
  - because i think i'll need it in a minute
  - so i can get on with things
  - while i finish this
  - and then we're done for now i think
shapes:
  - "{context}, so {req}"
  - "{context}. anyway, {req}"
  - "{context} and, {req} {after}"
  - "{req}, {context}"
  - "{context}, {req}, {after}"
  - "so {context} and well, {req}"
  - "ok {context}. {req}? {after}"
  - "{context}, {req} if that's alright"
