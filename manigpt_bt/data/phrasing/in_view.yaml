# Turns about what is in view that ask for nothing: what is on the table, questions about an
# object, tasks done with an object (the arm only hands things over, so all are respond()).
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language").
# `groups`: human-side templates by group, each in up to three sets: `first`, `added` (round 11,
# used with --more-templates; ids <group>.b.<nnn>) and `extra` (round 20, with --extra-templates;
# ids <group>.c.<nnn>). A template's id is its place in its set (<group>.<nnn> in `first`), and the
# test split holds out whole ids: add a template at the end of its set, never in the middle, or every
# later id and the held-out draw move. [a|b|] alternations, {slot} fields (manigpt_bt/data/templating.py).

groups:
  # "what can you see?"
  scene_all:
    first:
    - what can you see?
    - what's on the table?
    - what have you got there?
    - what do you have?
    - '[what''s|what is] in front of you?'
    - '[tell me|list] what''s on the table.'
    - what [stuff|things] [is|are] there?
    - '[anything|what''s] [good|useful] on the table?'
    - '[so|ok], what [have we got|do we have] here?'
    - what [objects|items] [can you see|are in front of you]?
    - '[describe|name] [the table|what you see].'
    - '[what''s|what is] [around|near you|on there]?'
    - '[do you see|can you see] anything [useful|I could use]?'
    - '[so|ok|hey], what''s [there|here|on offer]?'
    added:
    - what [can you see|do you see] [right now|from where you are|]?
    - what's on the table[ at the moment|]?
    - tell me what's in front of you.
    - what [things|objects|bits and bobs] have you got [on the table|in front of you]?
    - can you list what's on the table for me?
    - run me through what you can see[, would you|].
    - is there anything on the table[ right now|]?
    - describe what's in front of you[, please|].
    - so what are we working with today?
    - what all things are there on the table?
    - I can't see from here, what's on the table?
    - give us a [rundown|quick rundown] of what's there.
    - what've we got?
    - what's within reach of you at the moment?
    - I'm blind as a bat without my glasses, what's out on the table?
    - yo what's on the table rn?
    - remind me what's on the table again?

  # {desc}: "what's the red thing?"
  scene_which:
    first:
    - what's {desc}?
    - '[what is|what''s] {desc} [over there|on the table|there]?'
    - '[hey,|] what''s {desc} called?'
    - '[i can''t see well,|] what''s {desc}?'
    - which thing is {desc}?
    - '[what do you call|what''s the name of] {desc}?'
    - '[tell me|any idea] what {desc} is.'
    added:
    - what is {desc} called[, again|]?
    - sorry, what's {desc} [exactly|supposed to be]?
    - do you know what {desc} is?
    - any idea what {desc} might be?
    - I can't work out what {desc} is, can you?
    - '{desc} over there, what''s that then?'
    - '{desc} is what?'
    - is there a [name|proper name] for {desc}?

  # {the}: a question about an object in view
  object_question:
    first:
    - what's {the} for?
    - how do you use {the}?
    - is {the} [any good|expensive|new|clean]?
    - where did {the} come from?
    - how [old|heavy|big] is {the}?
    - can {the} go in the [dishwasher|washing machine]?
    - do you like {the}?
    - who left {the} there?
    - is {the} mine or [yours|my sister's]?
    - how long does {the} last?
    - what's the best way to clean {the}?
    - what's {the} made of?
    - '[what colour|what color] is {the}?'
    - is {the} [broken|working|charged]?
    - how many [times|minutes] should I use {the}?
    - why is {the} [there|on the table]?
    - what would you use {the} for?
    - '[would|does] {the} [work|help] for a cold?'
    - '[how do I|how should I|what''s the best way to] [clean|store|fix|charge|open] {the}?'
    - '[is|are] {the} [safe|ok|alright] for [kids|dogs|the baby|a toddler]?'
    - '[does|do] {the} need [batteries|charging|washing]?'
    - '[how much|what] did {the} cost?'
    - '[can|could] you recycle {the}?'
    - '[where|which shop] [can|could] I buy {the}?'
    - is {the} [still|] [in date|any use|usable]?
    - '[have you seen|did you see] {the} before?'
    - '[what''s|what is] the [point|purpose] of {the}?'
    - '[do|would] you [recommend|rate] {the}?'
    - '[what''s|what is] {the} [called|for exactly] in [french|spanish|german]?'
    - '[how|where] do you [keep|put] {the}?'
    - '[will|would] {the} [break|melt|rust] if it gets wet?'
    - '[tell me|what can you tell me] about {the}.'
    - '[is|are] {the} [worth it|worth the money|any use]?'
    - '[what|which] [brand|make] is {the}?'
    - '[can|could] {the} be [fixed|repaired|washed]?'
    - '[how|when] [did|do] [you|we] get {the}?'
    - '[do|would] you [think|reckon] {the} [is|looks] [nice|ugly|old]?'
    added:
    - what's {the} [for|used for]?
    - is {the} [dishwasher|microwave|oven] safe?
    - who left {the} [there|out|lying around]?
    - how old is {the}, [roughly|do you reckon|any idea]?
    - any idea how much {the} cost?
    - is {the} [still working|broken] or what?
    - how does {the} [work|actually work]?
    - has {the} been [washed|cleaned][ yet|]?
    - is {the} full or empty?
    - is {the} safe to have around [the kids|small children|the dog]?
    - is {the} still hot?
    - do we still need {the}, or can it be thrown out?
    - does {the} [take batteries|need charging]?
    - why is {the} [on the table|out|here]?
    - is there anything in {the}?
    - tell me a bit about {the}.
    - is {the} recyclable?
    - has {the} [gone off|expired|passed its date]?
    - how long has {the} been sitting there?
    - what's written on {the}?
    - is {the} meant to look like that?
    - where does {the} [normally|usually] live?
    - is {the} [ours|yours|mine], or someone else's?
    - what's the story with {the}?
    - '{the} is for what purpose?'
    - is {the} any good, in your opinion?
    - ok but is {the} new? I've never seen it before.
    - could you describe {the} for me? My eyes aren't what they used to be.
    - what's {the} when it's at home?
    - is {the} sharp? I don't want to cut myself.
    extra:
    - '[hey, |so, |]where [could|would] I [buy|get] [another one like|a replacement for] {the}?'
    - do you know which [shop|store] {the} came from?
    - how much did {the} [cost|set us back]?
    - '[quick question, |]roughly how much would {the} cost [new|these days|to replace]?'
    - where did {the} come from[ originally|]?
    - who [bought|got us|picked up] {the}?
    - how long have we had {the} [for|now]?
    - what [exactly |]would you use {the} for?
    - what's the point of {the}[, actually|]?
    - how [do|would] I [use|work] {the}[ properly|]?
    - '[sorry, |]can {the} go in the dishwasher?'
    - would {the} survive [a run through the dishwasher|the microwave|being dropped]?
    - where [should|do] we [keep|store] {the}[ normally|usually|]?
    - how would [I|you] go about fixing {the}?
    - what kind of batteries would {the} take?
    - do you [reckon|think] {the} would be safe [around the kids|for a toddler|near the dog]?
    - could {the} be out of date by now?
    - '[hey, |]do you know whether anyone ever fixed {the}?'
    - what kind of material did they make {the} out of?
    - who [makes|made] {the}, do you know?
    - do you think we got our money's worth out of {the}?
    - what do you call {the} in [French|Spanish|German|Japanese]?
    - be honest, do you like the look of {the}?
    - who invented {the}[, out of interest|]?
    - when were things like {the} first invented?
    - so, um, what's the story behind {the}?
    - '[hang on, |]why have we got {the} [out|on the table]?'
    - did someone give us {the} as a [present|gift]?
    - '[excuse me, |]could you tell me what people use {the} for?'
    - how many years old do you reckon {the} might be?
    - '[price|cost] of {the}?'
    - any idea how much {the} would go for on [ebay|facebook marketplace]?
    - is it safe to [microwave|put boiling water in] {the}?
    - is it okay to leave {the} out in the sun?
    - is it worth [replacing|upgrading] {the}[ at some point|]?
    - is it normal for {the} to [smell like that|look like that|feel this sticky]?
    - do we need to [replace|get rid of] {the} [soon|yet]?
    - is there anything wrong with {the}, do you think?
    - '[honestly, |]did we pay too much for {the}?'
    - how long would you expect {the} to last?
    - whereabouts in town would they sell stuff like {the}?
    - can you [order|buy] {the} online, do you know?
    - did {the} come from [ikea|argos|target|the supermarket]?
    - what year did we get {the}[, do you remember|]?
    - was it [mum|mom|dad|grandma] who [bought|picked out] {the}?
    - I was wondering, what does one actually do with {the}?
    - sorry to bother you, but how do you turn on {the}?
    - what setting should I use to wash {the}?
    - does anyone in the house actually use {the}?
    - what's the difference between {the} and the [cheaper|newer] ones?
    - would {the} be recyclable or does that go in the [general waste|regular trash]?
    - '[gosh, |jeez, |]how on earth did {the} get so [dirty|scratched|dusty]?'
    - you don't happen to know if {the} came with a warranty, do you?
    - how much would it cost to [repair|get someone to fix] {the}?
    - are there any safety issues with {the} I should know about?
    - right, so my sister saw {the} on a video call the other day and keeps asking where we got that sort of thing, any idea?
    - '{the}: [recyclable|dishwasher safe|microwavable], yes or no?'

  # {name}: the same with the bare label (only for labels without "a": "ibuprofen", "tea bags")
  object_question_name:
    first:
    - is it [ok|safe|fine|bad] to [use|take|have] {name} [every day|at night|on an empty stomach|twice a day|with kids around]?
    - how [often|much] {name} should I [use|take]?
    - '[do|should] I need {name} for this?'
    - '[is there|are there] [any|more] {name} left?'
    - '[are|is] {name} [any good|bad for you|safe for kids]?'
    added:
    - how much {name} should I [use|put in]?
    - what do people [normally|usually] use {name} for?
    - how do you spell {name}?
    - what's the word for {name} in [French|Spanish|German|Hindi]?
    - do you keep {name} in the fridge or the cupboard?
    - any idea what {name} costs these days?
    - can you still use {name} after the [expiry|best-before] date?
    - should I keep {name} away from [the kids|the dog|pets]?
    - I've never [used|tried] {name} before, anything I should know?
    - what's actually in {name}, ingredient-wise?
    - is there a cheaper alternative to {name}?
    extra:
    - could {name} be bad for [your teeth|the dog|your stomach]?
    - where [can|would] I [buy|get] {name} [around here|cheaply|in bulk]?
    - how much does a pack of {name} usually cost?
    - who keeps buying {name}[, out of interest|]?
    - how long can {name} keep [once opened|in the cupboard]?
    - should {name} be kept in the fridge?
    - what's the [German|French|Spanish] word for {name}?
    - is it safe to take {name} [on an empty stomach|with coffee]?
    - what [exactly |]do people use {name} for?
    - '[hey, |]can {name} go off?'
    - who first came up with {name}, do you know?
    - do you reckon own-brand {name} would be just as good?
    - where does {name} actually come from, like originally?
    - quick question, how do you get rid of old {name} [safely|properly]?

  # {task}: frames for a task done with an object in view
  object_task:
    first:
    - '[can|could] you {task} for me?'
    - '{task}[ please|, would you]?'
    - would you {task}? [I can't be bothered|my hands are full|I'm scared of it]
    - '[i need you to|please] {task}.'
    - '[any chance you could|do you think you could] {task}?'
    - '[hey,|ok,] {task} for me[ while I grab a drink|, I''m busy|].'
    - '[i''d like you to|I want you to] {task}[ please|].'
    - '[be a dear and|be a star and] {task}.'
    - '[would you mind if you|could you maybe] {task}?'
    - '{task}, [thanks|cheers|ta].'
    - '[robot,|hey robot,] {task}[ now| right now|].'
    - '[go and|go] {task}[ for me|].'
    added:
    - I need you to {task} [now|before they get here].
    - go on, {task}.
    - quick, {task}!
    - your turn to {task}.
    - can you {task} while I [finish up|grab my coat]?
    - would you be able to {task}, [love|mate|dear]?
    - you can {task}, yes?
    - let's see you {task}.
    - how about you {task} this time?
    - since you're right there, could you {task}?
    - I'm all thumbs today, would you {task}?
    - please {task}, I'm running late.
    - do one thing, {task}.
    - kindly {task} at the earliest.

lists:
  # {the}: the tasks of object_task, things done *with* an object in view
  object_tasks:
  - '[turn|switch] {the} on'
  - light {the}
  - play {the}
  - shuffle {the}
  - '[fix|repair|mend] {the}'
  - '[clean|wash|wipe down] {the}'
  - set up {the}
  - plug {the} in
  - put {the} away in the cupboard
  - carry {the} upstairs
  - take {the} to the kitchen
  - fill {the} with water
  - empty {the} into the bin
  - charge {the}
  - '[warm|heat] {the} up'
  - cook {the}
  - '[cut|chop] {the} up'
  - '[read|check] {the} for me'
  - '[open|unlock] {the}'
  - '[fold|iron] {the}'
  - '[tidy|sort] {the}'
  - '[refill|top up] {the}'
  - '[sharpen|tune] {the}'
  - '[paint|decorate] {the}'
  - '[weigh|measure] {the}'
  - '[test|try out] {the}'
  - '[polish|dust] {the}'
  - '[assemble|put together] {the}'
  - '[hang|stick] {the} on the wall'
  - '[water|feed] {the}'
  - '[wrap|gift-wrap] {the}'
  - '[label|sign] {the}'
  - '[inflate|blow up|pump up] {the}'
