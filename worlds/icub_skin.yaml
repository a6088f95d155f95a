# robots/icub with its whole generated skin (robots/icub/skin/, tools/robots/generate_icub_skin.py:
# 2028 taxels on both forearms, palms, upper arms and the torso) in the Gazebo home pose, and a
# ball that falls onto the left forearm: proximity on skin/l_forearm/* then contact.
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
    position: [-0.2295, -0.1525, 0.19]   # 13 cm above the left forearm skin (taxel 205)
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
