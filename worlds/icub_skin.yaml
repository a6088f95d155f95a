# robots/icub with its whole generated skin (robots/icub/skin/, tools/robots/generate_icub_skin.py:
# 2028 taxels on both forearms, palms, upper arms and the torso) in the Gazebo home pose, and a
# ball thrown at the left forearm (aimed to meet taxel 205 along its normal after 0.1 s):
# proximity on skin/l_forearm/proximity, then touch on skin/l_forearm/{pressure,contacts}.
name: icub_skin
seed: 1
duration: 1.0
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
objects:
  - name: ball
    sphere: {radius: 0.02}
    position: [-0.2587, -0.0647, 0.0922]   # 10 cm out along taxel 205's normal
    velocity: [0.295, -0.887, 0.1355]       # 1 m/s along -normal, plus g T/2 up
    mass: 0.05
    stimulus: true
plugins:
  - type: skin
    params:
      parts:          # every part in the frame its position file names (frameName)
        l_forearm:   {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        r_forearm:   {layout: ../robots/icub/skin/right_forearm.txt, frame: icub/r_forearm_dh_frame}
        l_hand:      {layout: ../robots/icub/skin/left_hand.txt, frame: icub/l_hand_dh_frame}
        r_hand:      {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
        l_upper_arm: {layout: ../robots/icub/skin/left_upper_arm.txt, frame: icub/l_upper_arm}
        r_upper_arm: {layout: ../robots/icub/skin/right_upper_arm.txt, frame: icub/r_upper_arm}
        torso:       {layout: ../robots/icub/skin/torso.txt, frame: icub/chest}
