# confirm(x): the need was unclear, so offer x and act only on the person's answer.
#
# The offer is said and recorded as a turn of its own, so when the answer comes the model
# decides with "confirm(x) → offer" in the history and maps "yes" to grasp(x), "no" to respond().
# No answer within the timeout: this subtree fails with the timeout's reason, and the main tree
# replies from it (a polite give-up) and records that reply.
# Keys the main tree writes before this subtree runs; read only when this file is validated alone.
blackboard:
  provided: [/scene/description, /scene/objects, /dialogue/history, /dialogue/query, /dialogue/turn_id, /decision/action, /decision/confidence, /decision/target]
root:
  name: Confirm and wait
  memory: true
  sequence:
    - behaviour: generate_reply
      name: Word the offer
    - behaviour: say
      name: Make the offer
    - behaviour: record_turn
      name: Record the offer
    - name: Answer within the time
      timeout:
        behaviour: wait_for_utterance
        name: Wait for the answer
      seconds: 30
      reason: nobody answered the offer
    - behaviour: decide
      name: Decide on the answer
    - behaviour: safety_guard
      name: Safety check of the answer
    - name: Act on the answer
      memory: true
      selector:
        - name: Grasp it
          memory: true
          sequence:
            - behaviour: action_is
              name: grasp?
              params: {action: grasp}
            - include: grasp.yaml
        - name: Refuse it
          memory: true
          sequence:
            - behaviour: action_is
              name: refuse?
              params: {action: refuse}
            - include: refuse.yaml
        # respond() ("no, thanks") needs no action, and a second confirm(y) is offered by the
        # main tree's reply and answered in the next turn: both only need the reply.
        - behaviour: action_is
          name: Only a reply
          params: {action: respond}
        - behaviour: action_is
          name: Another offer
          params: {action: confirm}
