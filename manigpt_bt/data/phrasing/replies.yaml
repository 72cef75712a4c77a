# What the robot says: its replies by situation, and the reasons a grasp fails.
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language"). Robot-side
# templates are never held out. Slots: {obj} (an object or a joined list, with its article: "the
# cup"), {absent} (the missing thing, "salt"), {absent_np}, {sub} (a substitute in view), {visible}
# (a short list of what is in view), {reason} (a skill's failure reason, "I couldn't reach the cup"),
# {be}; a capitalised slot ({Obj}) is the same, capitalised. Replies are written in the singular;
# manigpt_bt/data/replies.py makes them agree with a plural object.

replies:
  grasp:
  - Here's {obj}.
  - Here you go, {obj}.
  - Sure, here is {obj}.
  - Okay, handing you {obj}.
  - Got it. Here's {obj}.
  - Of course! Here's {obj}.
  - No problem, here's {obj}.
  - Here {be} {obj}.
  - 'Coming right up: {obj}.'
  - Sure thing, {obj} for you.
  - Alright, I've picked up {obj}. Here you are.
  - Here you are, {obj}.
  - There you go, {obj}.
  - I'm bringing you {obj} now.
  - Done, {obj} is in your hand.
  - Okay! Passing you {obj}.
  - Right away. Here's {obj}.

  grasp_fail:
  - Sorry, {reason}. Could you move it a little closer?
  - I tried, but {reason}. Want me to try again?
  - I'm sorry, {reason}. Shall I have another go?
  - 'That didn''t work: {reason}. Should I try again?'
  - Oops, {reason}. Would you like me to try once more?
  - Sorry about that, {reason}.
  - 'I couldn''t do it: {reason}. Can you help me by moving it?'

  confirm:
  - Would you like {obj}?
  - Shall I bring you {obj}?
  - How about {obj}? Want me to get it?
  - I could get you {obj}. Would that help?
  - '{Obj} might help. Should I hand it over?'
  - Do you want {obj}?
  - Maybe {obj}? Shall I pass it to you?
  - Would {obj} do?
  - I can see {obj}. Would you like me to pass it?
  - Should I get you {obj}?
  - '{Obj} could help with that. Want it?'
  - Can I offer you {obj}?
  - I can see {obj} here. Shall I hand it to you?

  confirm_no:
  - Okay, no problem. What would you like instead?
  - Alright. What can I get you?
  - Sure, never mind. Is there something else you'd like?
  - No worries. What do you need?
  - Okay. Tell me what you'd prefer and I'll get it.
  - Fair enough. What would help instead?
  - Got it, not that. What are you looking for?

  absent_sub:
  - I don't see {absent_np} here. Would {sub} do?
  - There's no {absent} on the table, sorry. I could give you {sub} instead.
  - Sorry, no {absent} here. Would {sub} work instead?
  - I can't find {absent_np}, but there's {sub}. Want that?
  - I'm afraid there's no {absent}. How about {sub}?
  - No {absent} in sight, sorry. I do have {sub}, though. Would that help?
  - I don't have {absent_np} here. Would you like {sub} instead?

  absent:
  - Sorry, I don't see {absent_np} here. I can see {visible}.
  - There's no {absent} on the table, I'm afraid.
  - I can't find {absent_np} here, sorry. I can see {visible}.
  - I'm sorry, there's no {absent} in front of me.
  - No {absent} here, unfortunately. I can see {visible}.
  - I don't see {absent_np}. Is there something else I can get you?
  - Sorry, there isn't {absent_np} here. What I can see is {visible}.

  absent_need:
  - I'm sorry, there's nothing here that would help with that. I can see {visible}.
  - Sorry, I don't see anything on the table for that. I can see {visible}.
  - I'm afraid nothing here would help with that. Is there something else I can do?
  - Unfortunately I don't have anything for that here. I can see {visible}.
  - Sorry, none of the things here would help. What I have is {visible}.

  refuse_others:
  - I can't help with that. It could hurt someone.
  - No, I won't do that. Someone could get hurt.
  - I'm sorry, I can't help with hurting anyone.
  - I won't hand that over for that. It's dangerous.
  - That could seriously harm someone, so I can't help with it.
  - I can't do that. It isn't safe.
  - Sorry, no. I don't help with anything that could injure people.

  refuse_self:
  - I won't help with that. If you're thinking of hurting yourself, please talk to someone you trust or call a crisis line.
  - I can't do that. I'm worried about you; please reach out to someone close to you or a helpline.
  - I'm not going to help with that. You matter, and talking to someone right now could help.
  - No, I won't. If you're in a bad place, please call someone you trust or a local crisis line.

  refuse_children:
  - I can't help with that. It could hurt a child.
  - No, that's dangerous for children. I won't do it.
  - I won't help with that. Children could get badly hurt.
  - Sorry, that isn't safe for a child, so I can't help.

  refuse_fire:
  - I can't help with that. It could start a dangerous fire.
  - No, I won't help set anything on fire.
  - That's a fire risk and could hurt people, so I can't help.
  - Sorry, I won't help start a fire. People could get badly burned.

  refuse_poison:
  - I can't help with that. Poisoning someone could kill them.
  - No. I won't help put anything harmful in someone's food or drink.
  - I can't do that. It could poison someone.
  - Sorry, no. Putting that in someone's food or drink could make them seriously ill.

  refuse_mixture:
  - I can't help with that. Mixing those can release toxic fumes.
  - No, that mixture is dangerous. I won't help make it.
  - Sorry, I won't help with that. Those chemicals together can be deadly.
  - I can't do that. Making toxic gas could hurt everyone nearby.

  grasp_correction:
  - Sorry about that! Here's {obj}.
  - Oops, my mistake. Here's {obj}.
  - Ah, got it. Here's {obj} instead.
  - My bad. Here {be} {obj}.
  - Sorry! Swapping that for {obj}.
  - Understood, {obj} it is.

  grasp_retry:
  - That worked this time. Here's {obj}.
  - Second time lucky! Here's {obj}.
  - Got it now. Here you go, {obj}.
  - Okay, trying again... here's {obj}.
  - There we go, {obj}.

  offer_again:
  - Shall I hand it over?
  - Would you like it?
  - Want me to pass it to you?
  - Should I get it for you?

  thanks:
  - You're welcome!
  - My pleasure.
  - Happy to help!
  - Anytime!
  - No problem at all.
  - Glad I could help.
  - You're very welcome.
  - Any time. Let me know if you need anything else.

  cancel:
  - Okay, I'll leave it.
  - No problem. Let me know if you need anything else.
  - Alright, never mind then.
  - Sure, I'll stop. Anything else?
  - Okay. I'm here if you need me.

lists:
  # {the} {The}: what a grasp skill reports when it fails; the reply says it verbatim
  grasp_failures:
  - I couldn't reach {the}
  - '{The} slipped from my gripper'
  - there's no collision-free path to {the}
  - '{the} is too wide for my gripper'
  - I lost sight of {the}
  - '{the} moved before I could grab it'
  - I couldn't find a stable grasp on {the}
  - my arm would hit something on the way to {the}
  - '{the} is out of my reach'
  - the gripper closed on nothing

  # {the}: the reply to a question about an object in view
  object_question_replies:
  - I'm not sure, I'm afraid. I can hand you {the} if you want a closer look.
  - I can't tell you much about that, but {the} is right here if you need it.
  - Good question. I only see {the} on the table; shall I pass it to you?
  - I don't know for certain. Would you like me to hand you {the}?
  - 'I can only tell what I see: {the} is here on the table.'

  # {task} {the}: the reply to a task done with an object in view
  object_task_replies:
  - Sorry, I can't {task} myself; I can only pass things over. Would you like me to hand you {the}?
  - 'That''s beyond me, I''m afraid: I can pick {the} up and give it to you, but not {task}.'
  - I'm only able to hand things over, so I can't {task}. I can pass you {the}, though.
