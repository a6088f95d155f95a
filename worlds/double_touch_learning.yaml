# Tactile-motor learning by double touch (Roncone et al. 2016, Table 1 "bare" double touch,
# Fig 4, Table 5 top row). The iCub touches eight taxels on the inner part of its left
# forearm with the index fingertip of its right hand, one trial after another: inverse
# kinematics over both arms (engine/robot/ik_solver.h) puts the fingertip on the chosen
# taxel with the finger along its normal; the finger descends along the normal and touches
# the skin (a physical contact: self-collision is on between the index finger and the
# forearm). No vision: the fingertip is sensed through the kinematics (a robot stimulus
# frame), and the learner turns every touch into positives for the touched taxels and
# negatives for the rest of the forearm. The learned ridge crosses TTC = 0 at D ~ 0 (the
# kinematic loop between the arms is exact here; the paper found no offset either).
# Outputs: <out>/pps_model.json, landscapes of the touched taxels (<out>/pps_landscapes/),
# touch_trials.csv; summary.json: self_touch (trials, successes within 1 cm),
# session (Table 5), plugins.pps.taxels.<id>.regression_offset_m (Fig 8).
# Run: periskin run worlds/double_touch_learning.yaml   (-> out/double_touch_learning)
name: double_touch_learning
seed: 5
duration: 545.0        # 60 trials of 9.0 s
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
    stimulus_frames:   # the skin senses the fingertip pad through the kinematics
      - {frame: r_hand_index_tip, radius: 0.008}
    self_collision: [[r_hand_index, l_forearm]]   # the finger presses the forearm's skin
plugins:
  - type: double_touch
    name: touch
    params:
      taxel_frame: l_forearm_dh_frame
      # the representatives of the inner strip of robots/icub/skin/left_forearm.txt
      # (taxels 195, 207, ..., 279), positions and normals in F
      positions: [-0.035501, -0.021625, -0.003425, -0.032328, -0.035875, -0.010997,
                  -0.035501, -0.050125, -0.003425, -0.032328, -0.064375, -0.010997,
                  -0.035501, -0.078625, -0.003425, -0.032328, -0.092875, -0.010997,
                  -0.035501, -0.107125, -0.003425, -0.032328, -0.121375, -0.010997]
      normals: [-0.959486, 0, -0.281757, -0.873728, 0, -0.486415,
                -0.959486, 0, -0.281757, -0.873728, 0, -0.486415,
                -0.959486, 0, -0.281757, -0.873728, 0, -0.486415,
                -0.959486, 0, -0.281757, -0.873728, 0, -0.486415]
      finger_frame: r_hand_index_tip
      finger_radius: 0.008
      trials: 60
      order: random
      # The finger descends 12 cm along the normal at 4 cm/s: the descent takes 3 s, the
      # learner's buffer window, so the fast move to the pre-touch posture stays out of it.
      approach_distance: 0.12
      approach_speed: 0.04
      press_depth: 0.002
      move_time_s: 1.2
      hold_s: 0.3
      pause_s: 0.2
  - type: skin
    rate_hz: 20
    priority: 0
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
      stimulus_point: nearest     # D to the fingertip pad's surface
  - type: pps
    rate_hz: 20
    priority: 10
    params:
      parts:
        l_forearm: {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
      learning: true
      plot_taxels: [l_forearm/219, l_forearm/243]
