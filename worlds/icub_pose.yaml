# robots/icub holding the home posture under gravity while both arms move through a scripted
# joint trajectory (shoulders forward and back, elbows bending), recorded at 50 Hz.
name: icub_pose
seed: 1
duration: 6.0
physics:
  time_step: 0.001
  substeps: 2
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    initial_joints:   # the Gazebo home pose (rad)
      l_shoulder_pitch: -0.5236
      l_shoulder_roll: 0.5236
      l_elbow: 0.7854
      r_shoulder_pitch: -0.5236
      r_shoulder_roll: 0.5236
      r_elbow: 0.7854
plugins:
  - type: joint_trajectory
    name: arms
    params:
      robot: icub
      times:            [0,       1.5,     3.0,     4.5,     6.0]
      joints:
        l_shoulder_pitch: [-0.5236, -1.0,    -0.5236, -0.2,    -0.5236]
        l_elbow:          [0.7854,  1.4,     0.7854,  0.4,     0.7854]
        r_shoulder_pitch: [-0.5236, -0.2,    -0.5236, -1.0,    -0.5236]
        r_elbow:          [0.7854,  0.4,     0.7854,  1.4,     0.7854]
        l_wrist_prosup:   [0.0,     0.5,     0.0,     -0.5,    0.0]
  - type: ground_truth
    rate_hz: 50
    priority: 10
    params: {contacts: true}
  - type: recorder
    priority: 100
    params: {topics: [robot/icub/joints]}
