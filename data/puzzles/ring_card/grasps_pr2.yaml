# The ring's grasp set for the real PR2 (robot_pr2.yaml): grasps.yaml's 24 grasps (paper
# section III-B, Fig. 2; see that file for the layout), with one change. The PR2's
# fingertip pads are wider than pr2_arms' (about 26 mm), and on the side grasps the pad
# on the ring's concave inner surface sinks at its corners by the sagitta,
# 46 - sqrt(46^2 - 13^2) = 1.9 mm, over the set's 1.5 mm. The side grasps' tool centre is
# therefore 0.4 mm nearer the ring's centre than the tube's centre line: the inner pad
# sinks 1.5 mm at its corners, the outer one 0.4 mm at its middle (`regrip grasps check
# --robot robot_pr2.yaml`: deepest 1.48 mm). The aligned grasps are unchanged.
# Written by a one-off script from grasps.yaml (radius 50 -> 49.6 mm on side_*).
format: regrip-grasps/1
object: ring
grasps:
  - id: aligned_025
    arms: [left, right]
    grasp_pose: {p: [0.045315, 0.021131, 0.0], q: [0.153046, 0.153046, -0.690346, -0.690346]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_053
    arms: [left, right]
    grasp_pose: {p: [0.029964, 0.040027, 0.0], q: [0.316513, 0.316513, -0.632313, -0.632313]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_081
    arms: [left, right]
    grasp_pose: {p: [0.007508, 0.049433, 0.0], q: [0.460933, 0.460933, -0.536228, -0.536228]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_110
    arms: [left, right]
    grasp_pose: {p: [-0.016728, 0.047119, 0.0], q: [0.577615, 0.577615, -0.407874, -0.407874]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_138
    arms: [left, right]
    grasp_pose: {p: [-0.036998, 0.033633, 0.0], q: [0.659536, 0.659536, -0.254975, -0.254975]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_166
    arms: [left, right]
    grasp_pose: {p: [-0.048496, 0.012173, 0.0], q: [0.701768, 0.701768, -0.086731, -0.086731]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_194
    arms: [left, right]
    grasp_pose: {p: [-0.048496, -0.012173, 0.0], q: [0.701768, 0.701768, 0.086731, 0.086731]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_222
    arms: [left, right]
    grasp_pose: {p: [-0.036998, -0.033633, 0.0], q: [0.659536, 0.659536, 0.254975, 0.254975]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_250
    arms: [left, right]
    grasp_pose: {p: [-0.016728, -0.047119, 0.0], q: [0.577615, 0.577615, 0.407874, 0.407874]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_279
    arms: [left, right]
    grasp_pose: {p: [0.007508, -0.049433, 0.0], q: [0.460933, 0.460933, 0.536228, 0.536228]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_307
    arms: [left, right]
    grasp_pose: {p: [0.029964, -0.040027, 0.0], q: [0.316513, 0.316513, 0.632313, 0.632313]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: aligned_335
    arms: [left, right]
    grasp_pose: {p: [0.045315, -0.021131, 0.0], q: [0.153046, 0.153046, 0.690346, 0.690346]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_025
    arms: [left, right]
    grasp_pose: {p: [0.044952, 0.020962, 0.0], q: [0.596368, 0.379928, 0.596368, -0.379928]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_053
    arms: [left, right]
    grasp_pose: {p: [0.029724, 0.039707, 0.0], q: [0.670921, 0.223304, 0.670921, -0.223304]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_081
    arms: [left, right]
    grasp_pose: {p: [0.007448, 0.049038, 0.0], q: [0.705100, 0.053242, 0.705100, -0.053242]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_110
    arms: [left, right]
    grasp_pose: {p: [-0.016594, 0.046742, 0.0], q: [0.696846, -0.120025, 0.696846, 0.120025]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_138
    arms: [left, right]
    grasp_pose: {p: [-0.036702, 0.033364, 0.0], q: [0.646657, -0.286068, 0.646657, 0.286068]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_166
    arms: [left, right]
    grasp_pose: {p: [-0.048108, 0.012076, 0.0], q: [0.557553, -0.434896, 0.557553, 0.434896]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_194
    arms: [left, right]
    grasp_pose: {p: [-0.048108, -0.012076, 0.0], q: [0.434896, -0.557553, 0.434896, 0.557553]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_222
    arms: [left, right]
    grasp_pose: {p: [-0.036702, -0.033364, 0.0], q: [0.286068, -0.646657, 0.286068, 0.646657]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_250
    arms: [left, right]
    grasp_pose: {p: [-0.016594, -0.046742, 0.0], q: [0.120025, -0.696846, 0.120025, 0.696846]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_279
    arms: [left, right]
    grasp_pose: {p: [0.007448, -0.049038, 0.0], q: [0.053242, 0.705100, 0.053242, -0.705100]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_307
    arms: [left, right]
    grasp_pose: {p: [0.029724, -0.039707, 0.0], q: [0.223304, 0.670921, 0.223304, -0.670921]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
  - id: side_335
    arms: [left, right]
    grasp_pose: {p: [0.044952, -0.020962, 0.0], q: [0.379928, 0.596368, 0.379928, -0.596368]}
    grasp_posture: {opening: 0.008}
    pre_grasp_posture: {opening: 0.03}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    grasp_quality: 1.0
