# Learning peripersonal space from external objects seen by the eyes (Roncone et al. 2016,
# Table 3 and Fig 8): objects loom toward the left forearm of robots/icub, touch it and go;
# the eye cameras (30 Hz) see them, the object tracker (motion detection, CamShift, stereo,
# Kalman filter) estimates their position and velocity, and the gaze keeps them in view.
# Two learners on the same trials and seed:
#   pps         from ground truth (skin block `skin`: the world's stimulus bodies), part l_forearm;
#   pps_vision  from the visual estimates (skin block `skin_vision`: world_stimuli false,
#               sources vision/object_tracker/sources), part l_forearm_vision — the same
#               layout and frame, the same touches (physics contacts).
# pps_compare (summary.json plugins.pps_compare) measures how close the two representations
# are (mean |activation difference| over taxels with data) and both regression offsets
# (Fig 8: the visual learner's offset shows the vision error).
name: external_objects_visual
seed: 1
duration: 120.0
physics:
  time_step: 0.001
  substeps: 2
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    initial_joints:   # home pose; head turned down and left, toward the left forearm (rad)
      l_shoulder_pitch: -0.5236
      l_shoulder_roll: 0.5236
      l_elbow: 0.7854
      r_shoulder_pitch: -0.5236
      r_shoulder_roll: 0.5236
      r_elbow: 0.7854
      neck_pitch: -0.69
      neck_yaw: 0.55
      eyes_tilt: -0.45
plugins:
  - type: looming
    priority: 0
    params:
      robot: icub
      frame: l_forearm_dh_frame
      target: [-0.037, -0.07, 0.012]     # on the forearm skin (robots/icub/skin/left_forearm.txt)
      normal: [-0.95, 0, 0.3]
      body_part: left_forearm
      count: 30
      start_delay_s: 0.5
      pause_s: 1.0
      start_distance: [0.2, 0.3]
      cone_half_angle_deg: 25
      landing_radius: 0.02
      speed: [0.1, 0.2]
      motion: approach_retreat
      hold_s: 0.3
      stop_distance: -0.003
      shapes: [sphere]
      size: [0.02, 0.03]
  - type: camera
    priority: 1
    params: {robot: icub, depth: false}
  - type: object_tracker
    priority: 2
    params: {name: object}
  - type: gaze
    priority: 3
    params: {robot: icub, target_topic: vision/object_tracker/markers}
  - type: skin
    priority: 4
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
  - type: skin
    name: skin_vision
    priority: 4
    params:
      world_stimuli: false
      sources: [vision/object_tracker/sources]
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
