# Learning peripersonal space from external objects (Roncone et al. 2016, "tactile-visual"
# learning from external objects; Table 5 bottom row, Figs 5-7). An experimenter presents a
# ball again and again to three skin areas of the iCub — the internal and external sides of
# the left forearm and the palm of the right hand — touching the skin and taking the ball
# away. The skin samples each stimulus every 50 ms (D and TTC per taxel, eqs. 1-2; ground
# truth positions until the vision pipeline lands), and the learner turns each touch into
# positive samples for the touched taxels and negative ones for the rest of the part.
# Robot: robots/icub in the Gazebo home posture; torso, neck and eyes locked (they do not take
# part, and fewer dofs make the physics faster).
# Outputs: <out>/pps_model.json (the model avoidance.yaml and reaching.yaml load), histograms,
# landscape plots of one taxel per area (<out>/pps_landscapes/), loom_approaches.csv and
# loom_distances.png; summary.json: approaches, session (Table 5: simulated time, trials,
# samples per taxel), per-taxel regression offsets (Fig 8).
# Run: periskin run worlds/external_objects_learning.yaml   (-> out/external_objects_learning)
name: external_objects_learning
seed: 3
duration: 450.0        # 162 approaches end by ~440 s (seed 3)
physics:
  time_step: 0.001
  substeps: 1
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    initial_joints:    # the Gazebo home posture (rad)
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
      targets:           # representative taxels of robots/icub/skin (position, normal in F)
        left_forearm_under: {frame: l_forearm_dh_frame, target: [-0.025, -0.064, 0.034], normal: [-0.678, 0, 0.735]}
        left_forearm_inner: {frame: l_forearm_dh_frame, target: [-0.032, -0.064, -0.011], normal: [-0.874, 0, -0.486]}
        right_palm:            {frame: r_hand_dh_frame, target: [-0.015, 0.0, 0.0], normal: [0, 0, 1]}
      target_order: random
      count: 162            # paper Table 5: 53 + 34 + 77 trials
      start_delay_s: 0.5
      pause_s: 0.5
      start_distance: [0.25, 0.35]
      cone_half_angle_deg: 30
      landing_radius: 0.02
      speed: [0.1, 0.2]
      motion: approach       # touch, hold, taken away
      hold_s: 0.3
      stop_distance: -0.004  # presses 4 mm into the skin
      shapes: [sphere]       # the learning object: a ball
      size: [0.025, 0.035]
  - type: skin
    rate_hz: 20              # 50 ms sampling (paper and original)
    priority: 0
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        r_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
      stimulus_point: nearest   # D to the ball's surface (the balls differ in size)
  - type: pps
    rate_hz: 20
    priority: 10
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        r_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
      learning: true
      plot_taxels: [l_forearm/39, l_forearm/231, r_hand/112]
