# The grasp subtree: fetch /decision/target and hand it to the person (docs/motion.md).
#
# locate → choose a grasp → pre-grasp (planned) → straight approach → close → lift → check →
# carry to the hand-over pose → check again → let go when taken → home.
# Each step fails with a reason the reply can say ("the cup is too wide for my gripper"). When one
# fails, the fetch is tried once more (a light object nudged by the fingers is usually still there;
# the approach re-checks it with the wrist camera); when that fails too, "recover" lets go, takes the
# arm home, and still fails, so the reason stands.
# memory: true everywhere: a running step (the arm moving) is resumed, not restarted, next tick.
blackboard:
  provided:
    - /decision/target   # decide writes the first object of grasp(x)
    - /scene/objects     # perceive writes what the camera saw
root:
  name: Grasp
  memory: true
  sequence:
    - name: Fetch or recover
      memory: true
      selector:
        - name: Fetch, twice if need be
          attempts: 2
          retry:
            name: Fetch
            memory: true
            sequence:
              - behaviour: locate_target
              - behaviour: choose_grasp
              - behaviour: move_to_pregrasp
              - behaviour: approach
              - behaviour: close_gripper
              - behaviour: lift
              - behaviour: verify_grasp
                name: holding it?
              - behaviour: move_to_handover
              - behaviour: verify_grasp
                name: still holding it?
              - behaviour: release_on_take
              - behaviour: move_home
        - behaviour: recover
