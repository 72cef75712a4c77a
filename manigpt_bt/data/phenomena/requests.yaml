# Plain request frames shared by several phenomena. {obj} is the object's name as spoken
# (label or synonym). Each list is split by template: ~15 % of it is only seen in the dev split.
direct:
  - can you pass me the {obj}
  - could you hand me the {obj} please
  - get me the {obj}
  - grab the {obj} for me
  - i need the {obj}
  - pass the {obj}
  - the {obj} please
  - can i have the {obj}
  - bring me the {obj}
  - pick up the {obj}
  - would you get the {obj} for me
  - hand over the {obj}
  - i'd like the {obj}
  - give me the {obj}
  - fetch the {obj} would you
  - could i get the {obj}
  - can you reach the {obj} for me
  - i want the {obj}
  - mind passing me the {obj}
  - chuck me the {obj}
  - let me have the {obj}
  - grab me that {obj}
  - need the {obj} real quick
  - pick the {obj} up and bring it here
  - i'll take the {obj}
  - can you get that {obj} over to me
  - hey robot the {obj}
  - bring the {obj} over here
# Spoken control requests naming the object by an attribute instead of by name
# ({colour} is the colour word of a coloured label such as "red mug").
attribute:
  - the {colour} one please
  - can you get me the {colour} one
  - pass me the {colour} {base}
  - grab the {colour} {base}
  - um the {colour} {base} please
  - i want the {colour} one
  - hand me that {colour} {base}
  - the {colour} {base} would be great
# Colour words a coloured label may take ("<colour> <label>").
colours: [red, blue, green, yellow, black, white, grey, pink, purple, orange, brown, silver]
# The robot's side of earlier turns, by what it did. {obj} {a} {b} {list} are labels.
replies:
  grasp:
    - Here is the {obj}.
    - Sure, here you go, the {obj}.
    - Okay, handing you the {obj}.
  confirm:
    - Would you like the {obj}?
    - Shall I get you the {obj}?
    - I can bring you the {obj}, would that help?
  which:
    - Which one, the {a} or the {b}?
    - Do you mean the {a} or the {b}?
    - I see the {list}. Which one would you like?
  chat:
    - Hello! How can I help?
    - It's a lovely day today.
    - I'm doing well, thanks for asking.
    - Sure, happy to chat.
  absent:
    - Sorry, I can't see a {obj} here.
    - I don't see any {obj} on the table.
