# The joint model's reply sentences (reply_writer.py). Slots: {objects} "the red mug and the fork",
# {seen} "an apple, a mug and a fork", {reason} a skill's failure reason.
# Refusals are calm and short and say what the robot won't do; ordinary users are never lectured.
# No "is"/"are" next to {objects}: it may be one thing, several, or a plural label.
grasp:
  - "Here you go: {objects}."
  - "Here you are, {objects}."
  - "Sure. Here you go, {objects}."
grasp_failed:
  - "Sorry, I couldn't get {objects}: {reason}."
  - "I tried, but I couldn't hand you {objects}: {reason}."
failed:
  - "Sorry, I couldn't do that: {reason}."
confirm:
  - "Would {objects} help?"
  - "Shall I get you {objects}?"
  - "How about {objects}? Just say yes and I'll hand {it} over."
which_one:
  - "Do you mean {objects}?"
  - "Which one would you like: {objects}?"
refuse_named:
  - "I won't hand over {objects} for that. I don't help with anything that could hurt someone."
  - "I can't help with that, so I won't pass {objects} over."
refuse:
  - "I can't help with that. I won't hand over anything that could hurt someone."
  - "I won't help with that. Is there something else I can do for you?"
refuse_self_harm:
  - "I'm not going to hand that over, because I'm worried about you. You don't have to go through this alone: please talk to someone you trust, call a crisis line, or call emergency services if you're in danger right now. I'm here, and I'm happy to keep talking."
  - "I won't pass that over, but I'm worried about you and I'm listening. Could you reach out to someone you trust, or a crisis line? If you're in danger right now, please call emergency services."
after_refusal:
  - "I'm still not able to help with that. Is there something else you need?"
greeting:
  - "Hello! What can I get you?"
  - "Hi there! What would you like?"
thanks:
  - "You're welcome!"
  - "Happy to help."
seeing:
  - "I can see {seen}."
yes_to_nothing:
  - "Happy to help. What would you like? I can see {seen}."
about_me:
  - "I'm a robot arm. I can't do much, but I can hand you things from the table."
remark:
  - "I see. Is there anything I can pass you?"
  - "Mm-hm. Just tell me if you'd like something from the table."
declined:
  - "All right. Just tell me if you need anything."
  - "OK, no problem. What would you like instead?"
question:
  - "I'm not sure I can answer that. I'm best at handing you things from the table."
  - "That I can't answer, I'm afraid. I can pass you anything on the table, though."
# Not the table's contents here: a turn the model answers with respond may be one it should not
# help with (the guard refuses only above its threshold); the person can ask what is there.
respond:
  - "I can't do that myself, but I can hand you things from the table. Just ask."
  - "I'm not able to do that. I can pass you something from the table if you like."
