# Kinova Gen3 7-DoF with vision module and Robotiq 2F-85: the settings manigpt-bt runs with.
# Where each number comes from is recorded in README.md beside this file.
name: kinova_gen3_2f85
urdf: kinova_gen3.urdf            # relative to this file
base_frame: base_link
tool_frame: tool_frame            # grasp centre between the pads, 0.120 m past end_effector_link
end_effector_frame: end_effector_link
arm_joints: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6, joint_7]

limits:
  # Kinova's recommended planning limits (ros_kortex moveit config), per joint.
  max_velocity_rad_s: [0.8727, 0.8727, 0.8727, 0.8727, 0.8727, 0.8727, 0.8727]
  max_acceleration_rad_s2: [1.0, 1.0, 1.0, 1.0, 10.0, 10.0, 10.0]
  max_cartesian_speed_m_s: 0.5
  # Position limits come from the URDF (joint_2/4/6 as published; the continuous joints +-2 pi).

named_poses:                      # rad, joint_1 .. joint_7
  home: [0.0, 0.26, 3.14, -2.27, 0.0, 0.96, 1.57]          # Kinova's Home
  retract: [0.0, -0.35, 3.14, -2.54, 0.0, -0.87, 1.57]     # Kinova's Retract
  # Wrist camera 0.66 m above the table top over (0.43, 0) m, looking straight down, image "up"
  # pointing away from the robot; solved with Pinocchio IK (README.md) and checked by tests.
  observe: [-0.0104, 0.2063, 3.162, -0.9459, -0.0046, -1.9895, 1.5786]
  # Tool at (0.45, -0.40, 0.35) m, gripper horizontal, pointing toward the front-right of the
  # table where a seated person reaches; fingers open vertically.
  handover: [0.7633, 0.5383, 3.0279, -2.2757, -0.1261, 1.2498, 0.0986]

gripper:
  joints: [left_finger_joint, right_finger_joint]   # each = half the opening width (m)
  stroke_m: [0.0, 0.085]
  speed_m_s: 0.15                 # 2F-85: 0.020 to 0.150 m/s
  force_n: 100.0                  # 2F-85: 20 to 235 N; a moderate household setting
  pad_friction: 1.2
  # Torsional friction of the pads' contact patch: without it a held box spins out of the grasp.
  pad_spinning_friction: 0.03
  # Rubber pads as a stiff soft contact (1 mm at 100 N): rigid pads squeeze thin objects out of a
  # grasp in pybullet, and much softer ones let 10 mm objects wedge between them and pop out.
  pad_stiffness_n_m: 100000.0
  pad_damping_n_s_m: 2000.0
  # Finger geometry for grasp planning, along the approach axis: the tool frame is this far past
  # the palm (the gripper base's face), and the pad tips this far past the tool frame.
  tool_past_palm_m: 0.035
  pad_tip_past_tool_m: 0.0175

camera:
  frame: camera_color_frame       # optical convention: z along the view, x right, y down in the image
  width_px: 640
  height_px: 480
  horizontal_fov_deg: 65.0        # Gen3 vision module colour sensor
  near_m: 0.03
  far_m: 3.0
  depth_noise_m: 0.0              # standard deviation of simulated depth noise

mount:
  # The arm is bolted to the table top: base_link's origin on the top surface.
  world_xyz_m: [0.0, 0.0, 0.75]   # base_link in the world (floor at z = 0)
  world_yaw_rad: 0.0

table:
  # A table in front of the robot, in the base frame: top surface at z = 0.
  center_xy_m: [0.45, 0.0]
  size_xy_m: [1.2, 1.2]
  thickness_m: 0.04
  height_m: 0.75                  # top above the floor
  friction: 0.6
  rgba: [0.62, 0.47, 0.32, 1.0]

workspace:
  # Where scenes place objects (object centres, base frame): the arm's comfortable top-down reach,
  # all of it in view from the observe pose.
  x_range_m: [0.33, 0.62]
  y_range_m: [-0.24, 0.24]
  min_gap_m: 0.02                 # free space kept between any two objects' footprints
