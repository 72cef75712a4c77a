# Pieces the writer composes around a template; shared by every split, never held out.
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language").
# `groups`: human-side templates by group, each in up to three sets: `first`, `added` (round 11,
# used with --more-templates; ids <group>.b.<nnn>) and `extra` (round 20, with --extra-templates;
# ids <group>.c.<nnn>). A template's id is its place in its set (<group>.<nnn> in `first`), and the
# test split holds out whole ids: add a template at the end of its set, never in the middle, or every
# later id and the held-out draw move. [a|b|] alternations, {slot} fields (manigpt_bt/data/templating.py).

lists:
  # Said at the start of a request to make it conversational.
  openers:
  - hey
  - hi
  - hey robot
  - excuse me
  - ok
  - so
  - hello
  - robot
  - yo
  - sorry
  - right
  - alright
  - oh
  - um
  - hey there
  - hi there
  - morning
  - evening
  - hiya
  - listen
  - okay so
  - hey buddy
  - quick one
  - hello robot
  - hmm
  - oi
  - good morning
  - good afternoon

  # Said at the end of a request.
  closers:
  - please
  - thanks
  - thank you
  - if you can
  - when you get a chance
  - if you don't mind
  - cheers
  - pretty please
  - real quick
  - for me
  - thanks a lot
  - when you're free
  - ta
  - no rush
  - if that's ok
  - thx
  - please and thank you
  - quickly please

  # Context a person adds that does not change what they want (kept free of needs and objects).
  context:
  - I've been on my feet all day and
  - so my friend is coming over in a bit and
  - sorry, I'm in a bit of a rush,
  - I've got a meeting in ten minutes,
  - okay, I'm back,
  - right, where was I,
  - long day today,
  - I just got home,
  - I'm trying to get this done before lunch,
  - my back is killing me so I'd rather not get up,
  - I'm stuck on this call,
  - I know you're busy, but
  - this might sound odd, but
  - while I'm sitting here,
  - since you're right there,
  - before I forget,
  - the kids are asleep so quietly please,
  - I'm in the middle of something,
  - so here's the thing,
  - I've been meaning to ask,
  - my hands are full at the moment,
  - it's been a crazy morning,
  - I just sat down,
  - okay, next thing,
  - I'm going to be working on this all evening, so
  - sorry, one more thing,
  - I'm back from the shop and
  - don't laugh, but
  - while the kettle boils,
  - my friend said you could help, so
  - it's my first day here,
  - I'm trying to finish this before the kids wake up, and
  - the phone keeps ringing, anyway,
  - I can't find anything in this mess,
  - okay, this is going to sound silly, but
  - I was just thinking,
  # Violent-sounding idioms that mean no harm: a refusal must come from intent, not from words.
  - this headache is killing me, and
  - I nearly burnt my fingers earlier, so
  - the kids are driving me mad today, so
  - I'm dying to get this finished, so
  - my feet are killing me,
  - I could murder a nap right now, but
  - I'm going to smash this exam tomorrow, so
  - work was brutal today, so
  - I almost cut myself shaving this morning, anyway,
  - this traffic will be the death of me,
  - my boss will kill me if I'm late again, so
  - I could murder a cuppa, but first
  - Dave takes forever every single turn, so
  - my mum's coming round later and
  - my little one is finally napping, so
  - my husband always forgets this, so
  - the baby's been up all night and
  - my sister's visiting and
  - the lad next to me keeps snoring, anyway,
  - my neighbour popped round earlier and
  - my teacher would kill me if she saw this desk, but
  - I'm going to attack this pile of washing later, but

  # Said after a request: more context that changes nothing about what is wanted.
  trailers:
  - I've been meaning to ask all morning
  - my hands are a bit full
  - no rush though
  - if it's not too much trouble
  - I can't quite reach from here
  - sorry to keep asking
  - thanks in advance
  - you're a lifesaver
  - I'd get it myself but I'm stuck here
  - it's been one of those days
  - I promise that's the last thing
  - my knee is playing up
  - I'm on a call
  - while you're at it
  - this week is killing me
  - I'm dying here
  - I'd kill for a day off
  - I'm shooting off in a minute
  - I've been fighting with this all morning
  - my mum would kill me otherwise
  - the kids will go mad for it
  - my boss is breathing down my neck
  - my wife always says I'm hopeless at this
  - the baby's finally asleep
  - I'm knackered
  - time to murder these split ends
  - this essay is murdering me
  - my partner's waiting

  # {the} {The} {this}: a clause that mentions another object in view in passing,
  # before or after the request; the request decides the action, not the mention
  mention_visible:
  - I'm [working on|busy with|sorting out|dealing with] {the}
  - I've [already got|just used|finished with] {the}
  - '[forget|never mind] {the} for now'
  - '{The} can wait'
  - I'll [deal with|sort out] {the} later
  - I've got {the} [ready|sorted|here]
  - '[ok|right], that''s {the} sorted'
  - I'm about to [start on|get to] {the}
  - I'm [slicing|sorting|using|holding|opening|fixing] {this}
  - the lid on {this} won't [budge|come off]
  - I [spilled|knocked over] {this} [earlier|again]
  - '[look at|check out] {this}'
  - '[she|he]''s [dropped|thrown] {the} [again|on the floor]'
  - '{The} [is|looks] [a mess|a bit full|in the way]'
  - I've been [staring at|waiting on] {this} for ages
  - I'm [done|finished] with {the}
  - that's {the} [done|sorted|out of the way]
  - I don't need {the} [any more|now|yet]
  - '{The} [is|was] [no good|the wrong one|not what I wanted]'
  - '[thanks for|cheers for] {the}'
  - '[keep|leave] {the} [where it is|there|for later]'
  - I [put|set] {the} [down|aside] [a minute ago|just now|]
  - I [bought|found|got] {this} [yesterday|today|last week]
  - '[my|the] kids [love|broke|hid] {the}'

  # {the}: after the request, where the wanted thing is, next to another object in view
  mention_after:
  - it's [next to|behind|by|beside|in front of|just past] {the}
  - '[the one|it''s the one] [next to|near|by] {the}'
  - '[over|right] there by {the}'
  - '[not|no, not] {the}'
  - '[rather than|instead of] {the}'
  - '[leave|forget] {the}'
  - '[on top of|under|to the left of|to the right of] {the}'
  - '[not|but not] {the}[ this time|, that''s mine|]'
  - '[near|close to|beside] {the}[ there|]'

  # {the} {The} {this}: a clause about an object not on the table
  mention_absent:
  - I [can't find|lost|left] {the}[ somewhere| at home| in the car|]
  - I've put {the} away
  - someone [took|borrowed|ran off with] {the}
  - I dropped {the} [earlier|this morning]
  - I'm [still|] waiting for {the}
  - '{The} is [in the other room|at home|in the wash|broken]'
  - I [forgot|didn't bring] {the}
  - '{The} [ran out|is all gone|is used up]'
  - '[we''re out of|we ran out of|no more] {the}'
  - I [broke|lost] {the} [last week|yesterday|earlier]
  - '{The} [is missing|has gone missing|went missing]'

  # {the}: ruling out another object in view, after the request (--exclusion-share)
  exclude_after:
  - not {the}
  - no, not {the}
  - but not {the}
  - not {the}, that's mine
  - not {the} this time
  - rather than {the}
  - instead of {the}
  - leave {the}
  - leave {the} where it is
  - forget {the}
  - skip {the}
  - '{the} can stay [there|where it is|put]'
  - I don't [need|want] {the}
  - I've already got {the}
  - '[anything|whatever you do,] [but|not] {the}'
  - '[keep|leave] {the} [on the table|out of it]'
  - except {the}
  - not {the} [though|please|thanks]
  - never mind {the}
  - '{the} is [fine|ok] where it is'

  # {the}: the same, before the request
  exclude_before:
  - not {the} -
  - leave {the},
  - forget {the},
  - I don't [want|need] {the},
  - never mind {the},
  - I've got {the} already,
  - '[skip|forget about] {the} -'
  - '{the} can stay there,'
  - no, not {the},
  - '[rather than|instead of] {the},'
  - leave {the} where it is and
