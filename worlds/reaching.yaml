# Reaching with arbitrary body parts ("catching"; Roncone et al. 2016, Fig 11, Tables 6-7):
# the model learned by worlds/external_objects_learning.yaml, learning off, and objects the
# learner never saw approaching the left forearm and the right palm; they stop 2 cm short of
# the skin, so only the arm closes the gap: above the threshold the controller (eq. 6) moves
# the activation-weighted point P of the activated part toward the object along +N at
# 0.10 m/s. Success: the object touches the part that the activation selected
# (summary.json reaching.success_rate; per approach selected_part / selected_contact).
# Needs: out/external_objects_learning/pps_model.json, or --set pps.model=FILE.
# Outputs: as worlds/avoidance.yaml.
name: reaching
seed: 7
duration: 295.0        # 45 approaches end by ~285 s (seed 7)
physics:
  time_step: 0.001
  substeps: 1
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    initial_joints:
      l_shoulder_pitch: -0.5236
      l_shoulder_roll: 0.5236
      l_elbow: 0.7854
      r_shoulder_pitch: -0.5236
      r_shoulder_roll: 0.5236
      r_elbow: 0.7854
    locked_joints: [torso_pitch, torso_roll, torso_yaw, neck_pitch, neck_roll, neck_yaw,
                    eyes_tilt, l_eye_pan_joint, r_eye_pan_joint]
plugins:
  - type: looming
    name: loom
    params:
      targets:
        left_forearm_under: {frame: l_forearm_dh_frame, target: [-0.025, -0.064, 0.034], normal: [-0.678, 0, 0.735]}
        left_forearm_inner: {frame: l_forearm_dh_frame, target: [-0.032, -0.064, -0.011], normal: [-0.874, 0, -0.486]}
        right_palm:            {frame: r_hand_dh_frame, target: [-0.015, 0.0, 0.0], normal: [0, 0, 1]}
      target_order: alternate
      count: 45
      start_delay_s: 0.5
      pause_s: 1.5           # the arm returns home between approaches (idle 1 s + 0.9 s)
      start_distance: [0.25, 0.35]
      cone_half_angle_deg: 30
      landing_radius: 0.01
      speed: [0.1, 0.2]
      motion: approach_retreat
      hold_s: 1.5            # time for the arm to close the gap
      stop_distance: 0.02    # stops 2 cm short of the skin: the arm must reach it
      shapes: [box, cylinder, capsule]   # unseen in learning (the paper's toy octopus)
      size: [0.02, 0.03]
      controller: ctl
  - type: skin
    rate_hz: 20
    priority: 0
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        r_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
      stimulus_point: nearest
  - type: pps
    rate_hz: 20
    priority: 10
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        r_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
      model: ../out/external_objects_learning/pps_model.json
      learning: false
      model_out: none
  - type: controller
    name: ctl
    rate_hz: 20            # the original ran at 20 Hz
    priority: 20
    params:
      parts: [l_forearm, r_hand]
      behaviour: reach
  - type: timeline          # Figs 10/11: distance, activation and contacts of three taxels
    name: timeline
    rate_hz: 20
    priority: 30
    params:
      taxels: [l_forearm/231, l_forearm/39, r_hand/112]
      controller: ctl
      threshold: 0.4
      plot_window_s: [0, 45]   # the first six approaches, as Figs 10/11
