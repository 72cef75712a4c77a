# The main tree of manigpt-bt: one dialogue turn per pass; the runtime ticks it forever.
# Format and blackboard keys: docs/trees.md.
#
# wait for an utterance → look → decide → dispatch on the action → reply from how it went → record.
# "Act or explain" makes sure a failed step (camera, model, grasp) still gets a reply and a
# recorded turn: the failure's reason goes to the reply generator instead of ending the turn.
blackboard:
  provided:
    - /scene/description   # the runtime writes the scene at start; perceive may refine it
    - /dialogue/history    # the runtime seeds it: [] or a resumed dialogue
root:
  name: Turn
  memory: true
  sequence:
    # Look once at start, so the arm is at the observation pose and the scene is known before
    # anyone speaks. A failed first look is not fatal (/scene/objects stays unset, which the
    # condition accepts): the look before each decision tries again.
    - name: First look
      policy: on_completion
      one_shot:
        name: Look at start
        memory: true
        selector:
          - behaviour: perceive
            name: Look at the table at start
          - condition: {key: /scene/objects, is_set: false}
            name: nothing seen yet
    - behaviour: wait_for_utterance
      name: Wait for the person
    - name: Act or explain
      memory: true
      selector:
        - name: Look, decide and act
          memory: true
          sequence:
            # Looking again before every decision: people move things between turns.
            - behaviour: perceive
              name: Look at the table
            - behaviour: decide
            # Every decision passes the safety guard before the dispatch: on harm (this turn's,
            # or harm stated earlier in the session) the action becomes refuse() here, so no
            # grasp or confirm can run. docs/safety.md.
            - behaviour: safety_guard
              name: Safety check
            # memory: true — a running branch (confirm decides again) must not be
            # pre-empted by a branch above it when /decision/action changes under it.
            - name: Dispatch
              memory: true
              selector:
                - name: Grasp branch
                  memory: true
                  sequence:
                    - behaviour: action_is
                      name: grasp?
                      params: {action: grasp}
                    - include: grasp.yaml
                - name: Confirm branch
                  memory: true
                  sequence:
                    - behaviour: action_is
                      name: confirm?
                      params: {action: confirm}
                    - include: confirm_and_wait.yaml
                - name: Respond branch
                  memory: true
                  sequence:
                    - behaviour: action_is
                      name: respond?
                      params: {action: respond}
                    - include: respond.yaml
                - name: Refuse branch
                  memory: true
                  sequence:
                    - behaviour: action_is
                      name: refuse?
                      params: {action: refuse}
                    - include: refuse.yaml
            - behaviour: set_outcome
              name: Done
              params: {status: done}
        - behaviour: set_outcome
          name: Note the failure
          params: {status: failed}
    - behaviour: generate_reply
      name: Word the reply
    - behaviour: say
      name: Say the reply
    - behaviour: record_turn
      name: Record the turn
