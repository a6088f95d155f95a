# A real iCub drives periskin (docs/real-robot.md): mode real_robot skips physics and paces
# the run to the wall clock. The yarp adapter injects the robot's encoders into the model,
# puts its compensated skin and skinManager contact lists on skin/<part>/{pressure,contacts},
# and moves the `ball` to the stimuli of /visuoTactileWrapper/events:o, so that the skin plugin
# (proximity only) gives the PPS learner its stimuli. The learner learns from the robot's own
# touches; the controller's avoidance goes back as joint velocity commands
# (/periskin/<part>/command:o, `[vel] ...` deg/s) and as aggregated PPS events
# (/periskin/pps_events_aggreg:o) for the original avoidance module.
#
# Before running: a yarpserver (or `periskin yarp-nameserver`), the robot's control boards,
# skinManager and a stimulus source must be up. For a robot on another machine set
# name_server_host, host: 0.0.0.0 and advertise_host (this machine's address on the robot's
# network), and wire_version to the robot's YARP major version (`yarp version`).
#
#   periskin run worlds/real_icub.yaml --out out/real_icub
#   yarp connect /periskin/pps_events_aggreg:o /avoidance/data:i       # the original module
#   yarp rpc /periskin/rpc:i        # set behaviour avoid|reach|off, learning on|off, help
name: real_icub
mode: real_robot
seed: 1
duration: 600                 # s of wall-clock time; summary.json and the model at the end
physics:
  time_step: 0.01             # the plugins' clock in real-robot mode (100 Hz); no physics
  substeps: 1
robots:
  - name: icub
    urdf: ../robots/icub/icub.urdf
    control: motor
objects:
  # The stimulus the adapter moves (no physics runs: it stays where the adapter puts it).
  - {name: ball, sphere: {radius: 0.05}, mass: 0.1, stimulus: true, position: [0, 0, -5]}
plugins:
  - type: yarp
    priority: -10             # inject the encoders before the controller runs
    params:
      mode: real
      name_server_host: 127.0.0.1
      name_server_port: 10000
      host: 127.0.0.1         # 0.0.0.0 (and advertise_host) for a robot on another machine
      wire_version: 3
      robot_prefix: /icub
      local_prefix: /periskin
      joint_parts: [torso, left_arm, right_arm, head]
      skin_parts: [left_forearm, left_hand, right_forearm, right_hand]
      skin_events_port: /skinManager/skin_events:o
      events_port: /visuoTactileWrapper/events:o
      stimulus_objects: [ball]
      pps_parts: [left_forearm, left_hand, right_forearm, right_hand]
      aggreg_threshold: 0.2
      controller: controller
      output: both
  - type: skin                # proximity of the ball; the robot's own skin gives the touch
    rate_hz: 50
    params:
      publish_touch: false
      parts:
        left_forearm:  {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        left_hand:     {layout: ../robots/icub/skin/left_hand.txt, frame: icub/l_hand_dh_frame}
        right_forearm: {layout: ../robots/icub/skin/right_forearm.txt, frame: icub/r_forearm_dh_frame}
        right_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
  - type: pps
    rate_hz: 50
    priority: 10              # after the skin, so each update sees its newest stimuli
    params:
      model: ""               # or a learned model: ours (.json) or the original .ini
      representation: paper
      stimulus_radius_m: 0.05
      parts:
        left_forearm:  {layout: ../robots/icub/skin/left_forearm.txt, frame: icub/l_forearm_dh_frame}
        left_hand:     {layout: ../robots/icub/skin/left_hand.txt, frame: icub/l_hand_dh_frame}
        right_forearm: {layout: ../robots/icub/skin/right_forearm.txt, frame: icub/r_forearm_dh_frame}
        right_hand:    {layout: ../robots/icub/skin/right_hand.txt, frame: icub/r_hand_dh_frame}
  - type: controller
    rate_hz: 50
    params:
      parts: [left_forearm, left_hand, right_forearm, right_hand]
      behaviour: avoid
