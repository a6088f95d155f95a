# robots/icub in the Gazebo home pose looking down at a table with coloured objects; a red
# ball passes slowly from left to right in front of the eyes. The eye cameras render at
# 30 Hz (colour and depth, published on camera/left/{image,depth} and camera/right/...);
# `periskin capture worlds/icub_cameras.yaml --frames 10 --out out/capture` writes them to
# PNG with intrinsics, extrinsics and ground-truth poses.
name: icub_cameras
seed: 1
duration: 2.0
physics:
  time_step: 0.001
  substeps: 2
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
    initial_joints:   # home pose, head tilted down towards the table (rad)
      l_shoulder_pitch: -0.5236
      l_shoulder_roll: 0.5236
      l_elbow: 0.7854
      r_shoulder_pitch: -0.5236
      r_shoulder_roll: 0.5236
      r_elbow: 0.7854
      neck_pitch: -0.35
      eyes_tilt: -0.2
objects:
  - name: table
    box: {size: [0.4, 0.8, 0.04]}
    position: [-0.42, 0, -0.02]
    motion: static
    color: [0.55, 0.4, 0.25, 1]
  - name: green_cube
    box: {size: [0.05, 0.05, 0.05]}
    position: [-0.35, -0.12, 0.025]
    motion: static
    color: [0.1, 0.8, 0.2, 1]
  - name: blue_cylinder
    cylinder: {radius: 0.025, length: 0.1}
    position: [-0.38, 0.12, 0.05]
    motion: static
    color: [0.15, 0.3, 0.9, 1]
  - name: red_ball
    sphere: {radius: 0.025}
    position: [-0.4, -0.2, 0.12]
    velocity: [0, 0.1, 0]
    motion: kinematic
    stimulus: true
    color: [0.9, 0.1, 0.1, 1]
plugins:
  - type: camera
    params: {robot: icub}
  - type: ground_truth
    rate_hz: 30
    params: {contacts: false}
