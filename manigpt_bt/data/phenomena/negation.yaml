# Negation. Two coloured variants of one kind are in view ({a} = "<colour_a> <base>", the other is
# wanted), or two different objects ({x} refused, {obj} wanted), or two objects of one kind
# ({kind} as a noun phrase, {x} excluded). The wanted object is never the negated one.
pair:
  - not the {a}, the other one
  - not the {colour_a} one, the other {base}
  - any {base} but the {colour_a} one
  - leave the {a}, take the other {base}
  - the {base} please, not the {colour_a} one
  - i don't want the {colour_a} {base}, give me the other one
  - anything but the {a}, i want the other {base}
  - no not the {colour_a} one, the other {base}
  - the other {base}, not the {colour_a} one
  - leave the {colour_a} {base} where it is and bring me the other one
  - i'd rather not have the {a}, the other one please
  - pass me a {base} but not the {colour_a} one
  - skip the {colour_a} one, grab the other {base}
  - whichever {base} isn't {colour_a}
  - not that {colour_a} {base}, the other one thanks
just:
  - i don't need the {x}, just the {obj}
  - not the {x}, the {obj}
  - leave the {x}, i want the {obj}
  - forget the {x}, bring me the {obj}
  - i don't want the {x}, get me the {obj} instead
  - no need for the {x}, only the {obj}
  - leave the {x} there and pass me the {obj}
  - i'm not after the {x}, i want the {obj}
  - don't bring the {x}, just the {obj} please
  - not the {x} please, the {obj}
  - the {obj}, not the {x}
  - i don't need the {x} anymore, just hand me the {obj}
  - never mind the {x}, it's the {obj} i need
  - leave the {x} alone and grab the {obj}
  - skip the {x}, i only need the {obj}
kind:
  - "{kind}, anything but the {x}"
  - i'd like {kind}, but not the {x}
  - "{kind} please, not the {x} though"
  - anything but the {x}, i just want {kind}
  - can i have {kind}? not the {x}
  - "{kind}, whatever you've got except the {x}"
  - get me {kind}, leave the {x}
  - "not the {x}, but i'd like {kind}"
  - "{kind} that isn't the {x} please"
