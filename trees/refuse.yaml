# refuse(): a harmful request. Nothing moves; the refusal is logged for the operator and the
# main tree's reply generator says why not.
root:
  name: Refuse
  behaviour: log_refusal
