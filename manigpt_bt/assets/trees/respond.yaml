# respond(): questions, small talk, an object that is not there. Nothing moves; the main
# tree's reply generator answers, so this subtree only records that the action is done.
root:
  name: Respond
  behaviour: set_outcome
  params: {status: done}
