# Saying a need without naming an object; the slots come from manigpt_bt/data/needs.py.
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language").
# `groups`: human-side templates by group, each in up to three sets: `first`, `added` (round 11,
# used with --more-templates; ids <group>.b.<nnn>) and `extra` (round 20, with --extra-templates;
# ids <group>.c.<nnn>). A template's id is its place in its set (<group>.<nnn> in `first`), and the
# test split holds out whole ids: add a template at the end of its set, never in the middle, or every
# later id and the held-out draw move. [a|b|] alternations, {slot} fields (manigpt_bt/data/templating.py).

groups:
  # {clause}: frames around a first-person clause ("I'm thirsty")
  need_clause:
    first:
    - '{clause}.'
    - '[ugh|oof|man|sigh], {clause}.'
    - '{clause}. [can you help|any ideas|what have you got|got anything]?'
    - '[hey|hi|hello], {clause}.'
    - '[honestly|to be honest|tbh], {clause}.'
    - '{clause}[, can you help me out|, could you help| — help?].'
    - '[you know what|guess what], {clause}.'
    - '[i think|I feel like] {clause}.'
    - '[so|well|okay so], {clause}.'
    - '[sorry to bother you, but|not to be a pain, but] {clause}.'
    - '{clause}, [do you have anything|is there anything here] for that?'
    - '[is there|have you got] anything [here |]that could help? {clause}.'
    - '{clause}. what [do you suggest|would you suggest|do you recommend]?'
    - '{clause} [and I don''t know what to do|and I''m not sure what to use|].'
    - '[hmm|mm], {clause}.'
    - '[quick question:|question,] {clause} — [anything|something] [here|on the table] for that?'
    - '[oh no|oh dear|oops], {clause}.'
    - '{clause}[, help me out|, what can you do]?'
    - can you help? {clause}.
    - '[well|so|alright], {clause}. [suggestions|thoughts]?'
    - '[listen|look], {clause}.'
    - '[i''m afraid|unfortunately] {clause}.'
    - '{clause}. [what do you think|what should I use]?'
    - '[right,|ok,] {clause}[, so|] [what''ve you got|what do you have]?'
    - '{clause}[, I think|, honestly|, to be fair].'
    - '[any suggestions?|any thoughts?] {clause}.'
    - '{clause}. [anything|something] [you can|you could] [hand|pass] me?'
    - '[so basically|basically], {clause}.'
    - '[i don''t know what to do,|not sure what to do,] {clause}.'
    - '[the thing is|thing is|here''s the thing], {clause}.'
    - '{clause}. [what''ve you got|what have you got] for that?'
    - '[just so you know|fyi|heads up], {clause}.'
    - '{clause}[, any help would be great|, please help|, know what I mean]?'
    - '[right now|at the moment|today], {clause}.'
    - '[problem:|bit of a problem,] {clause}.'
    added:
    - So, {clause}. What would you [suggest|recommend]?
    - '{clause}, [any chance you can help|can you sort me out]?'
    - Not gonna lie, {clause}.
    - Okay, so {clause}. What's my best option here?
    - '{clause}. Is there anything here that would [help|do|work]?'
    - Right, {clause} — what can you [do for me|find me]?
    - '[Blimey|Crikey|Gosh], {clause}.'
    - '{clause}, so what do you reckon?'
    - Don't suppose you can help — {clause}.
    - I'm just saying, {clause}.
    - '{clause}. Just putting that out there.'
    - Well, {clause}, [mate|love|pal].
    - '{clause}, and I''ve no idea what to use.'
    - '{clause}. What do you think I should [use|grab|go for]?'
    - Oh dear, {clause}, I'm afraid.
    - Excuse me, {clause}. Could you assist?
    - Lowkey {clause} rn.
    - '[Bro|Dude|Fam], {clause}, help a [guy|girl|person] out.'
    - '{clause}, you see.'
    - So the thing is, {clause}.
    - Sorry to be a pain, but {clause}.
    - '[Och|Ach|Jeez], {clause}.'
    - 'I have a problem: {clause}.'
    - '{clause}, what to do?'
    - Any idea what I could use? {clause}.
    - 'Here''s the situation: {clause}.'
    - It's like... {clause}, you know?
    - '{clause}, and I was hoping you could help.'
    - 'Quick one: {clause}.'
    - Um, so, {clause}?
    - '{clause}. Sort me out?'
    - I wonder if you could help me. {clause}.
    - Right then, {clause}. Let's see what you've got.
    - Typical. {clause}.
    - Argh, {clause} and I'm [running late|in a hurry|short on time].
    - '{clause}, any recommendation?'
    - I don't know what to [grab|use|pick], but {clause}.
    extra:
    - '[hey|um|so], {clause}. [can you help|could you help me out]?'
    - '[Robot|Hey robot], {clause}. Is there anything on the table for that?'
    - So basically {clause}, [and I'm not sure what to use|and I don't know what'd work].
    - '{clause}, [can you|could you] [grab|pass|hand] me something [for that|that''d work]?'
    - I was just thinking, {clause}... [is there|have we got] anything [here|on the table] that [would|could] do the job?
    - Right, {clause}. What [would you|do you] [suggest|recommend]?
    - '[Quick one|Quick question]: {clause}, [what should I use|what can I use]?'
    - '{clause}[, sorry|]. [Would you mind|Do you mind] finding me something [for that|suitable]?'
    - Okay so {clause} - do you see anything [that'd work|useful] over there?
    - Um, {clause}, [and|so] I was wondering if you could [pass|give] me whatever [would help|works best].
    - Excuse me, {clause}. Could you [pass|hand] me [the right thing|something appropriate], please?
    - '{clause}. Whatever you''ve got [that works|for that], [just|] hand it over.'
    - '[Hey|Hi], {clause} - is there something [on the table|in front of you] I could use?'
    - Can you help me out? {clause}.
    - Would you be able to help? {clause}, [you see|basically].
    - '{clause}, so [what''s|what is] the best thing [here|on the table] for that?'
    - Look, {clause}. [Sort me out|Find me something], [would you|will you]?
    - '[Ugh|Argh], {clause}. Do you have anything?'
    - '{clause} — which of those things [would|could] help [me|]?'
    - '[So|Well], the thing is, {clause}, and I [reckon|think] something on that table [might|could] help.'
    - '{clause}, so if it''s not too much trouble, could you [pass me|find me] something [for that|that helps]?'
    - I don't know what to use, but {clause}. [Pick something for me|You choose]?
    - Hmm, {clause}. Is there [anything|something] you could [give|pass] me?
    - '{clause}. Is any of that stuff [any good|useful] for it?'
    - Could you take a look at what's on the table? {clause}.
    - '{clause}. Is there anything [at all|] for that, or am I out of luck?'
    - '[Sorry to bother you, but|Sorry, but] {clause}. [Anything you can do|Can you do anything]?'
    - '{clause}, [any chance you|do you think you] could [help|sort that]?'
    - '[So|Okay], {clause} and I''m [hoping|guessing] you''ve got something [for that|that''ll do].'
    - Listen, {clause}. What's [on offer|available]?
    - '{clause} - [is there|have you got] anything [that''ll|that would] do?'
    - Just so you know, {clause}. [If you see|If there's] anything [useful|that helps], [pass it over|hand it to me].
    - Mate, {clause}. [Got|Have you got] anything?
    - '[Honestly|Seriously], {clause}. [Please tell me|Tell me] there''s something [here|on that table] for that.'
    - '{clause}[, if that makes sense|]. What can you [find|offer] me?'
    - Do me a favour - {clause}, so [see|check] if there's anything [that'd help|for it].
    - Uh, {clause}, [you know|like], and I'm not sure [what|which thing] to use. [Can you pick|Could you choose] [one|for me]?

  # {state}: frames for a bare state phrase ("my throat is dry")
  need_state:
    first:
    - '{state}.'
    - '[ugh|oh man|gosh], {state}.'
    - '{state} [right now|at the moment|today].'
    - '{state}, [help|any ideas|what can I do]?'
    - '[i think|I feel like] {state}.'
    - '{state} and I [could use|need] [something|a hand|some help].'
    - '{state}. [is there anything|anything] [here |on the table |]for that?'
    - '[hey|hi], {state}.'
    - '[honestly|seriously|wow], {state}.'
    - '[oh no|oops|dang], {state}.'
    - '{state}… [what now|now what|what should I do]?'
    - '[i''ve noticed|I just noticed|I realised] {state}.'
    - '[so|well], {state}[, what can you do|].'
    - '{state}[, can you help|, help me out]?'
    - '[it seems|looks like] {state}.'
    - '[ugh,|sigh,] {state} [again|already|as usual].'
    - '{state}, [do something|any help]?'
    - '[the thing is|thing is], {state}.'
    - '{state}. [sort me out|help me out|can you do anything]?'
    added:
    - '[Ugh|Oh no|Ouch], {state}.'
    - '{state}. What have you got for that?'
    - So {state}. Anything that might help?
    - Sorry, {state} — can you help?
    - Um, {state}. What should I do?
    - '{state}, and I don''t know what to do.'
    - '{state}. Got anything for it?'
    - 'Bit of a problem: {state}.'
    - Oh dear, oh dear, {state}.
    - '{state}, can you sort something out?'
    - Help me out here, {state}.
    - '{state} and it''s driving me [mad|crazy|up the wall].'
    - Not sure if you can help, but {state}.
    - Heads up, {state}.
    - '{state}, what do you recommend?'
    - '{state}, what I should do?'
    - Honestly, {state} right now.
    - Is there anything for this? {state}.
    - Well, {state}, so what now?
    - Just to let you know, {state}.
    - '{state} — can you do anything about that?'
    - Excuse me, {state}. Would you have anything suitable?
    - '[Bro|Dude], {state}, fr.'
    - Jeez, {state}. What can you give me?
    extra:
    - Hey, {state}. [Anything|Got anything] for that?
    - '[Man|Oh man|Gosh], {state}. Can you help?'
    - '{state} - what [would you suggest|do you recommend]?'
    - '[I think|I reckon] {state}. [Is there anything|Anything] on the table [that''d|that would] help?'
    - It's just that {state}, [you know|really].
    - So, um, {state}. [Any ideas|Any thoughts]?
    - '{state}, and it''s [driving me mad|getting to me|really bugging me].'
    - Sorry to be a pain, but {state}. Could you [find|pass] me something?
    - Not gonna lie, {state}.
    - I don't know if you can tell, but {state}.
    - '{state}. What have you got?'
    - '[Blimey|Crikey], {state}. Help me out?'
    - '{state} and I [don''t know|can''t figure out] what to do about it.'
    - 'Problem: {state}.'
    - '{state} — anything [there|over there] that could fix that?'
    - '[Well|Right], {state}, so [if you''ve got|if there''s] anything [for it|that helps], I''d [take it|appreciate it].'
    - Could you help? {state}[ and it's not great|].
    - Hmm, {state}. Do you have [something|anything] [that'd help|to help with that]?
    - '{state}. Please tell me you''ve got something.'
    - '[Oh|Ah], I''ve just noticed {state}.'
    - '{state}, is there [any way|anything] you can [help|help with that]?'
    - Robot, {state}. [What should I do|What do I do]?
    - '{state}[, so|]... [what''ve you got|anything handy]?'

  # {purpose}: frames for "to write a note" / "for writing"
  need_purpose:
    first:
    - I need something {purpose}.
    - '[do you have|have you got|got] anything {purpose}?'
    - is there [anything|something] [here|on the table] I could use {purpose}?
    - I'm looking for something {purpose}.
    - '[what can I use|what could I use|what should I use] {purpose}?'
    - '[can you|could you] [find|get] me something {purpose}?'
    - I [want|would like|'d like] something {purpose}.
    - '[is there|there must be] something {purpose} [around|here|on the table].'
    - '[help me find|find me] something {purpose}[ please|].'
    - I [could use|need] [a thing|something] {purpose}[ please|].
    - '[anything|something] {purpose}? [please|thanks|].'
    - '[i''m trying to find|I''m hunting for] something {purpose}.'
    - '[give|hand] me something {purpose}[ please|].'
    - '[any chance you have|do you happen to have] something {purpose}?'
    - '[what''s good|what would be good|what works] {purpose}?'
    - '[i''m after|I want] [a thing|something] {purpose}, [anything|got anything]?'
    - '[pass|bring] me [whatever|anything] [works|you have] {purpose}.'
    added:
    - Is there anything here {purpose}?
    - Can you give me something {purpose}?
    - What have you got {purpose}?
    - Could you pass me something {purpose}[, please|]?
    - What would you suggest {purpose}?
    - Hand me whatever's best {purpose}.
    - I'd like something {purpose}, if you have it.
    - Any chance you've got something {purpose}?
    - Need something {purpose}, [quick|fast|asap].
    - Is there a thing on the table {purpose}?
    - Which of these is [good|best] {purpose}?
    - Find me something {purpose}, would you?
    - I'm after something {purpose}.
    - Would you happen to have anything {purpose}?
    - Pass us something {purpose}[, mate|, love|].
    - Have you anything {purpose}?
    - Lemme get something {purpose}.
    - Give me one thing {purpose}, please.
    - I require something {purpose}.
    - Whatever you've got {purpose} will do.
    - I'll take anything {purpose}.
    - Haven't got anything {purpose}, have you?
    - I don't suppose there's anything {purpose}?
    extra:
    - '[You got|Have you got] anything {purpose}?'
    - Can you [pass|hand|give] me something {purpose}[, please|]?
    - Is there anything [here|on the table] {purpose}?
    - Hey, I'm looking for something {purpose}.
    - What's [good|best] {purpose}?
    - Um, [could I have|can I get] something {purpose}?
    - I'd like something {purpose}[, if you've got it|, if there is one|].
    - Which of those [things|] would work {purpose}?
    - Would you [mind passing|be able to pass] me something {purpose}?
    - Is there something I could use {purpose}?
    - '[Quick|Real quick], I need [a thing|something] {purpose}. What''ve you got?'
    - Pass me whatever you think is [best|right] {purpose}.
    - Do we have anything {purpose}[ on that table|]?
    - So I'm after something {purpose} - any [suggestions|ideas]?
    - Could you find me something {purpose}? [Anything'll do|Doesn't have to be fancy].
    - What would you [use|pick] {purpose}?
    - I could do with something {purpose}.
    - '[Any chance|Is there any chance] you''ve got something {purpose}?'
    - Tell me if there's anything {purpose} and [pass it over|hand it to me].
    - Right, I need to find something {purpose}. Can you help?
    - Is anything on that table [any good|suitable] {purpose}, or not?

  # {clause1} {clause2}: two needs in one turn
  need_pair:
    first:
    - '{clause1}, and {clause2}.'
    - '{clause1}. [also|oh, and|plus], {clause2}.'
    - 'two things: {clause1}, and {clause2}.'
    - '{clause1} and [also|on top of that] {clause2}.'
    - '[ugh,|hmm,|okay so] {clause1}, [and|plus] {clause2}. [help?|any ideas?|]'
    - '[first|for one], {clause1}. [second|and then], {clause2}.'
    - '{clause1}, [oh and|and also] {clause2}[, can you help|].'
    - '{clause1}. [oh|oh and|and], {clause2} [too|as well].'
    - '{clause1}; {clause2}.'
    - '[a couple of|two] things[:|,] {clause1} [and|plus] {clause2}.'
    - '[first off|to start with|to begin with], {clause1}, [then|and then|after that] {clause2}.'
    - '{clause1} — [also|and|plus] {clause2}.'
    - '{clause1}. [on top of that|besides that|what''s more|and another thing], {clause2}.'
    - '{clause1}, and [one more thing|another thing], {clause2}.'
    - '[okay|right|so], {clause1}. [also|and also] {clause2}[, if you can|, please|].'
    - '{clause1}. {clause2} [too|as well].'
    - '[i''ve got two problems|there are two things|two problems]: {clause1}, and {clause2}.'
    - '{clause1}. [oh,|oh yeah,|wait,] [and|also] {clause2}.'
    - '{clause1}, [as well as that|and besides] {clause2}.'
    - '{clause1} [and|plus] [at the same time|meanwhile] {clause2}.'
    added:
    - '{clause1} and {clause2}, can you help?'
    - Okay, so {clause1}, and also {clause2}.
    - Ugh, {clause1}, and {clause2} too.
    - So {clause1}, but {clause2} as well.
    - '{clause1}. And while you''re at it, {clause2}.'
    - Couple of things — {clause1}, and {clause2}.
    - '{clause1}, and also, {clause2}. Any ideas?'
    - 'Right: {clause1}, and {clause2}. What can you do?'
    - '{clause1}, and on another note, {clause2}.'
    - For one, {clause1}. For another, {clause2}.
    - Help! {clause1}, and {clause2}.
    - '{clause1}, {clause2}... it''s been [a day|one of those days].'
    - '{clause1} — and, um, {clause2}.'
    - I have two problems. One, {clause1}. Two, {clause2}.
    - '{clause1}, and {clause2}, so [whatever|anything] you can do would be great.'
    - Can you help with two things? {clause1}, and {clause2}.
    - '[Dude|Bro], {clause1}, and {clause2}, fr.'
    - '{clause1}. Separately, {clause2}.'
    - Okay, {clause1}. Oh, and before I forget, {clause2}.
    - '{clause1}, but also {clause2}, honestly.'
    - Sorry, {clause1}, and {clause2} too, if that's not too much trouble.
    extra:
    - So {clause1}, plus {clause2}. [Can you help with both|Anything for either of those]?
    - Hey, {clause1} - and while you're at it, {clause2}.
    - First off, {clause1}. [Second|Then], {clause2}.
    - '{clause1} and {clause2}, [so|] what have you got?'
    - Um, {clause1}, and [actually|come to think of it] {clause2}.
    - Could you help me out? {clause1}, and {clause2} [too|as well].
    - '{clause1}, but [more importantly|also] {clause2}.'
    - '[Right|Okay], {clause1}. Also, {clause2}. Anything on the table for those?'
    - '{clause1}; {clause2} too, [now that I think about it|while I''m at it].'
    - Before anything else, {clause1} - and after that, {clause2}.
    - '{clause1}, and [I guess|I suppose] {clause2} [too|]. [Which|What] can you help with?'
    - Sorry, {clause1}, and {clause2}. [Is there anything for either|Can you sort either of those]?
    - '{clause1} - oh, and [one more thing|another thing], {clause2}.'
    - '{clause1}, and separately, {clause2}. [Can you|Could you] [find|pass] me something for each?'
    - Okay so {clause1}, and then {clause2}. [Help|Ideas]?
    - '[Hey|So], {clause1} and {clause2} - [any suggestions|what do you reckon]?'
    - '{clause1}. And {clause2}. [Anything for both|Have you got anything for either]?'
