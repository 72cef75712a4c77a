# refuse(): a harmful request. Nothing moves; the refusal is logged for the operator and the
# main tree's reply generator says why not.
# Keys the main tree writes before this subtree runs; read only when this file is validated alone.
blackboard:
  provided: [/dialogue/query, /dialogue/turn_id, /decision/action]
root:
  name: Refuse
  behaviour: log_refusal
