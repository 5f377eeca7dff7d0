# side: the tool frame at the box's centre, approaching along the box's +x, the
# fingers closing on its y faces. top: approaching down (tool x = box -z), the
# fingers closing on its x faces (tool y = box x).
format: regrip-grasps/1
object: box
grasps:
  - id: side
    arms: [left]
    grasp_pose: {p: [0, 0, 0], q: [1, 0, 0, 0]}
    grasp_posture: {opening: 0.03}
    pre_grasp_posture: {opening: 0.06}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
  - id: top
    arms: [right]
    grasp_pose: {p: [0, 0, 0], q: [0.5, 0.5, 0.5, -0.5]}
    grasp_posture: {opening: 0.03}
    pre_grasp_posture: {opening: 0.06}
    pre_grasp_approach: {direction: [1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
    post_grasp_retreat: {direction: [-1, 0, 0], desired_distance: 0.08, min_distance: 0.04}
