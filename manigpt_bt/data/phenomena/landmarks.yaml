# "The X <prep> the Y": both X ({obj}) and the landmark Y ({landmark}) are in view; the
# wanted object is X, never the landmark.
preps: ["on", next to, in, under, behind, beside, in front of, by, near, to the left of, to the right of, on top of, right beside, just behind, over by]
templates:
  - can you pass me the {obj} {prep} the {landmark}
  - get me the {obj} {prep} the {landmark}
  - the {obj} {prep} the {landmark} please
  - grab the {obj} that's {prep} the {landmark}
  - i want the {obj} {prep} the {landmark}
  - could you hand me that {obj} {prep} the {landmark}
  - bring me the {obj} sitting {prep} the {landmark}
  - the {obj} there {prep} the {landmark} can i have it
  - see the {landmark}? the {obj} {prep} it, that one
  - pick up the {obj} {prep} the {landmark} for me
  - there's a {obj} {prep} the {landmark}, pass it over
  - i need that {obj}, the one {prep} the {landmark}
  - um the {obj} {prep} the {landmark}
  - fetch the {obj} that is {prep} the {landmark} please
  - you know the {landmark}? grab the {obj} {prep} it
  - the one {prep} the {landmark}, the {obj}
  - could i have the {obj} lying {prep} the {landmark}
  - pass that {obj} over, it's {prep} the {landmark}
  - hand me the {obj} just {prep} the {landmark} thanks
  - get the {obj} from {prep} the {landmark}
