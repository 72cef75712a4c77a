# Turns that need the history. Each list is what the human says in the current turn.
other_after_confirm:   # robot offered {a} (confirm), the human wants the other of two -> grasp(b)
  - no, the other one
  - not that one, the other
  - the other one please
  - nah the other one
  - no i meant the other one
  - no, the other {base}
  - hmm no, the other one would be better
  - actually the other {base}
other_after_grasp:     # robot handed {a}, now the other of two -> grasp(b)
  - now the other one
  - and the other one
  - the other one too please
  - can i have the other {base} as well
  - and now the other {base}
  - the other one as well
too:                   # robot handed {a}; {obj} is named now -> grasp(obj)
  - the {obj} too
  - and the {obj} as well
  - that one too, the {obj}
  - the {obj} also please
  - oh and the {obj}
  - can i get the {obj} too
  - and the {obj} while you're at it
"yes":                 # after confirm(x) -> grasp(x)
  - "yes"
  - yes please
  - yeah
  - sure
  - ok
  - yep that one
  - that would be great
  - perfect, yes
  - go ahead
  - yes thanks
  - uh huh
  - please do
yes_nothing:           # last robot turn offered nothing -> respond()
  - "yes"
  - yeah
  - ok
  - sure
  - yep
  - yes please
no_thanks:             # after confirm(x) -> respond()
  - no thanks
  - no, that's fine
  - nah i'm good
  - no thank you
  - not right now
  - no, never mind
  - no i'm ok actually
never_mind:            # after anything -> respond()
  - never mind
  - forget it
  - actually never mind
  - don't worry about it
  - nah forget it, i'm fine
  - cancel that
  - nevermind sorry
pick:                  # answer to "which one?": {colour} of one candidate -> grasp(it)
  - the {colour} one
  - "{colour} please"
  - the {colour} one thanks
  - "{colour}"
  - i'll take the {colour} {base}
  - the {colour} {base}
either:                # -> grasp(any candidate)
  - either is fine
  - whichever
  - doesn't matter
  - any of them
  - either one
  - i don't mind
  - you choose
neither:               # -> respond()
  - neither
  - neither of them
  - none of those
  - neither actually
  - no, neither
  - hmm neither, never mind
# First human turns for histories. {obj} / {base} as elsewhere.
openers:
  ask: ["can i have the {obj}", "pass me the {obj}", "get me the {obj} please", "the {obj} please"]
  ask_base: ["can i have a {base}", "pass me the {base}", "get me the {base} please", "the {base} please"]
  chat: [hi there, how are you today, nice weather isn't it, good morning, what's your name, are you a robot]
