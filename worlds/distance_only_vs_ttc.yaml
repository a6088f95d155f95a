# Distance-only versus D x TTC (Roncone et al. 2016, Fig S2). Two learners on the same skin
# learn from a short Monte Carlo shower (80 throws, as worlds/single_taxel_montecarlo.yaml),
# one with the paper's 2D representation (D x TTC) and one with the distance-only (1D)
# representation. Then one sphere approaches the taxel along its normal from 0.5 m to
# 0.03 m and recedes the same way at 6 cm/s: the 2D taxel falls silent as soon as the sphere
# recedes (TTC < 0), the 1D taxel stays active until the sphere leaves the 0.2 m field.
# Output: <out>/pass_timeline.png (distance and both activations over time) and its CSV.
name: distance_only_vs_ttc
seed: 2
duration: 520.0
physics:
  time_step: 0.01
  substeps: 1
objects:
  - name: slab
    box: {size: [0.2, 0.2, 0.02]}
    position: [0, 0, -0.01]
    motion: static
    color: [0.3, 0.3, 0.8]
plugins:
  - type: shower
    params: {count: 80, speed_mps: [0.05, 0.07], radius_m: 0.005, mass_kg: 0.1}
  - type: approach_recede
    name: pass
    priority: 20
    params:
      target: [0, 0, 0]
      direction: [0, 0, 1]
      start_distance_m: 0.5     # outside the shower's start zone (0.25-0.30 m)
      closest_distance_m: 0.03
      speed_mps: 0.06
      start_time_s: 500.0       # after the shower (80 throws end by ~400 s)
      radius_m: 0.005
      activation_topics: [pps_2d/mc/activations, pps_1d/mc/activations]
      taxel: 0
  - type: skin
    rate_hz: 20
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      pressure_gain: 200
  - type: pps
    name: pps_2d
    rate_hz: 20
    priority: 10
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      representation: paper
      stimulus_radius_m: 0.005
      topic_prefix: pps_2d
  - type: pps
    name: pps_1d
    rate_hz: 20
    priority: 10
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      representation: distance_only
      stimulus_radius_m: 0.005
      topic_prefix: pps_1d
