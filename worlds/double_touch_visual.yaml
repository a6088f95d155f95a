# Double touch with vision (Roncone et al. 2016, Table 2): robots/icub touches taxels of its
# left forearm with its right index fingertip (double_touch: IK postures, approach along the
# taxel normal, hold, retreat); a red marker on the fingertip's nail (attach; purely visual,
# collides: false) is seen by the eye cameras (30 Hz), found and triangulated by
# marker_tracker, filtered, and followed by the gaze. Robot self-collision between the
# index finger and the left forearm is on, so the finger's touches are physics contacts
# the forearm skin feels (the learners' positives).
# Two learners on the same trials and seed:
#   pps         from the fingertip itself (skin block `skin`: sources stimulus/touch/sources,
#               the fingertip pad as double_touch publishes it), part l_forearm;
#   pps_vision  from the marker's visual estimate (skin block `skin_vision`: sources
#               vision/marker_tracker/sources), part l_forearm_vision, same layout and touches.
# The marker sits 11 mm from the pad's centre (on the nail side), so the visual stimulus is
# offset from the true one by that much plus the vision error; pps_compare (summary.json
# plugins.pps_compare) gives the representations' difference and both regression offsets.
name: double_touch_visual
seed: 1
duration: 100.0
physics:
  time_step: 0.001
  substeps: 2
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    self_collision: [[r_hand_index, l_forearm]]   # the finger's touches are contacts
    initial_joints:   # home pose; head turned down and left, toward the left forearm (rad)
      l_shoulder_pitch: -0.5236
      l_shoulder_roll: 0.5236
      l_elbow: 0.7854
      r_shoulder_pitch: -0.5236
      r_shoulder_roll: 0.5236
      r_elbow: 0.7854
      neck_pitch: -0.69
      neck_yaw: 0.45
      eyes_tilt: -0.45
objects:
  - name: marker
    sphere: {radius: 0.005}
    motion: kinematic
    collides: false
    color: [0.9, 0.05, 0.05, 1]
plugins:
  - type: double_touch
    name: touch
    priority: 0
    params:
      robot: icub
      taxel_frame: l_forearm_dh_frame
      # taxels of robots/icub/skin/left_forearm.txt's upper edge (normal 21 deg from +z
      # toward -x), 2 cm apart along the forearm
      positions: [-0.0134, -0.05, 0.0415, -0.0134, -0.07, 0.0415, -0.0134, -0.09, 0.0415]
      normals: [-0.3617, 0, 0.9323]
      finger_frame: r_hand_index_tip
      trials: 20
      order: random
      approach_distance: 0.04
      approach_speed: 0.05
      press_depth: 0.002
      move_time_s: 1.5
      hold_s: 0.3
      pause_s: 0.3
  - type: attach
    priority: 0
    params:
      robot: icub
      objects:
        marker: {frame: r_hand_index_tip, position: [-0.008, 0, -0.011]}
  - type: camera
    priority: 1
    params: {robot: icub, depth: false}
  - type: marker_tracker
    priority: 2
    params: {name: fingertip_marker, radius_m: 0.008}
  - type: gaze
    priority: 3
    params: {robot: icub, target_topic: vision/marker_tracker/markers}
  - type: skin
    priority: 4
    params:
      world_stimuli: false
      sources: [stimulus/touch/sources]
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
  - type: skin
    name: skin_vision
    priority: 4
    params:
      world_stimuli: false
      sources: [vision/marker_tracker/sources]
      parts:
        l_forearm_vision: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
  - type: pps
    rate_hz: 50
    priority: 10
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
  - type: pps
    name: pps_vision
    rate_hz: 50
    priority: 10
    params:
      topic_prefix: pps_vision
      parts:
        l_forearm_vision: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
  - type: pps_compare
    priority: 20
    params:
      reference_model: pps_model.json
      reference_part: l_forearm
      compare_model: pps_vision_model.json
      compare_part: l_forearm_vision
