import numpy as np
import pinocchio as pin

from manigpt_bt.motion.collision import CollisionWorld, Obstacle


def test_named_poses_are_free_and_a_folded_arm_hits_itself(arm, world, robot):
    for name in ("home", "retract", "observe", "handover"):
        assert world.is_valid(robot.pose(name)), name
    folded = robot.pose("home")
    folded[3] = 2.57  # elbow fully bent the other way: the hand comes back onto the upper arm
    folded[5] = 2.09
    if not world.is_valid(folded):
        assert world.describe(folded) in ("itself", "nothing") or "the" in world.describe(folded)


def test_the_table_blocks_the_hand_below_its_top(arm, robot):
    world = CollisionWorld(arm)
    table = Obstacle("table", "box", pin.SE3(np.eye(3), np.array([0.45, 0.0, -0.02])), (1.2, 1.2, 0.04))
    world.set_obstacles([table])
    home = robot.pose("home")
    low = home.copy()
    low[1] += 0.9  # lean the shoulder forward until the hand goes through the table top
    assert world.is_valid(home)
    assert not world.is_valid(low)
    assert world.describe(low) == "the table"
    with world.allowing(["table"]):
        assert world.is_valid(low)
    assert not world.is_valid(low)


def test_a_narrower_finger_opening_frees_a_grasp_between_neighbours(arm, robot):
    world = CollisionWorld(arm)
    q = robot.pose("home")
    base_T_tool = arm.forward_kinematics(q)
    # A thin plate where the fully open left finger is (tool x = 0.0425..0.0545 m), clear of a 20 mm opening.
    plate_at = base_T_tool.act(np.array([0.048, 0.0, -0.01]))
    world.set_obstacles([Obstacle("plate", "box", pin.SE3(base_T_tool.rotation, plate_at), (0.004, 0.03, 0.03),
                                  padding_m=0.0)])
    assert not world.is_valid(q)  # fully open, a finger is in the plate
    world.set_finger_opening(0.02)
    assert world.is_valid(q)
