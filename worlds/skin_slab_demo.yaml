# A taxel slab (5 x 5 taxels on a static box) and a ball dropped onto it: the skin reports
# the ball in its receptive fields (proximity, stimuli with D and TTC) while it falls, then
# pressure and one contact event once it rests on the taxels.
name: skin_slab_demo
seed: 1
duration: 1.0
physics:
  time_step: 0.001
  substeps: 2
objects:
  - name: slab
    box: {size: [0.1, 0.1, 0.02]}
    position: [0, 0, 0.5]
    motion: static
    color: [0.3, 0.3, 0.8]
  - name: ball
    sphere: {radius: 0.02}
    position: [0.002, 0.001, 0.75]
    motion: dynamic
    mass: 0.1
    rolling_friction: 0.01
    color: [0.9, 0.2, 0.2]
    stimulus: true
plugins:
  - type: skin
    rate_hz: 50
    params:
      parts:
        slab:
          layout: ../robots/taxel_slab/slab_skin.txt
          frame: slab                 # a world object; robot links/frames later
          position: [0, 0, 0.01]      # X_FP: the patch on the slab's top face
      rays: 1
      range: 0.2
      half_angle_deg: 50
      contact_radius: 0.01
  - type: recorder
    priority: 100
    params:
      topics: [skin/slab/proximity, skin/slab/stimuli, skin/slab/pressure, skin/slab/contacts]
