# Margin of safety: avoidance with the learned peripersonal space (Roncone et al. 2016,
# "Exploitation of the learned representations", Figs 10-11, Tables 6-7). The model learned
# by worlds/external_objects_learning.yaml is loaded with learning off, and an object the
# learner never saw (boxes, cylinders and capsules instead of the ball) approaches the left
# forearm and the right palm. Each taxel's activation (eqs. 4-5) rises as the object comes
# near and fast enough; above the threshold (0.4) the controller (eq. 6) moves the
# activation-weighted point P of the threatened part away along -N at 0.10 m/s, and returns
# home after 1 s without threat. The object stops where the part was when it started (an
# experimenter aiming at the arm), so the arm keeps its margin only by moving.
# The same approaches with the controller off touch the skin:
#   periskin run worlds/avoidance.yaml --set ctl.behaviour=off --out out/avoidance_off
# Reaching with the same learned field: worlds/reaching.yaml.
# Needs: out/external_objects_learning/pps_model.json
#   (periskin run worlds/external_objects_learning.yaml), or --set pps.model=FILE.
# Outputs: summary.json approaches (per approach body_part, min_distance_m, contact),
# margin_of_safety, joint_ranges_deg (Table 6), end_effector_ranges_m (Table 7);
# loom_distances.png, ctl_speed.png, timeline.csv and timeline.png (Figs 10/11).
name: avoidance
seed: 7
duration: 265.0        # 45 approaches end by ~257 s (seed 7)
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
      landing_radius: 0.02
      speed: [0.1, 0.2]
      motion: approach_retreat
      hold_s: 0.5
      stop_distance: -0.008  # would press 8 mm into the skin: every approach touches unless the arm moves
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
      behaviour: avoid
  - type: timeline          # Figs 10/11: distance, activation and contacts of three taxels
    name: timeline
    rate_hz: 20
    priority: 30
    params:
      taxels: [l_forearm/231, l_forearm/39, r_hand/112]
      controller: ctl
      threshold: 0.4
      plot_window_s: [0, 45]   # the first six approaches, as Figs 10/11
