# The single-taxel Monte Carlo (Roncone et al. 2016, Fig 15; Figs 2-3) on the bus: a virtual
# taxel with three neighbouring virtual taxels (robots/taxel_slab/montecarlo_skin.txt) on a
# static slab, a shower of 500 small spheres thrown from 0.25-0.30 m toward landing points
# scattered around the taxel at constant speed, the skin sampling at 20 Hz (50 ms), and two
# learners on the same stimuli:
#   pps        clean measurements (Fig 2): the learned ridge crosses TTC = 0 at D = 0;
#   pps_offset a -0.10 m systematic D offset plus Gaussian measurement noise (Fig 3: 1 mm
#              per axis on positions, 1 cm/s on velocities, as measured from the original
#              data): the ridge moves to D = -0.10 m and the landscape broadens.
# Outputs: <out>/pps_landscapes/ and <out>/pps_offset_landscapes/ (surface and heat map of
# taxel 0), both models, histograms, and summary.json plugins.<instance>.taxels.0.
# regression_offset_m / width_m. Parameters: measured values of the original data
# (plugins/pps/README.md, "Single-taxel Monte Carlo"); the paper's text in comments.
name: single_taxel_montecarlo
seed: 1
duration: 2500.0          # 500 throws of ~4.7 s each end by ~2370 s (seed 1); the shower stops after `count`
physics:
  time_step: 0.01
  substeps: 1
  gravity: [0, 0, -9.81]  # the shower cancels gravity on its spheres
objects:
  - name: slab
    box: {size: [0.2, 0.2, 0.02]}
    position: [0, 0, -0.01]     # top face at z = 0, the taxel at the origin
    motion: static
    color: [0.3, 0.3, 0.8]
plugins:
  - type: shower
    params:
      count: 500                    # paper and original data: 500
      target: [0, 0, 0]
      normal: [0, 0, 1]
      start_distance_m: [0.25, 0.30]  # measured ("blue sector" in the paper)
      start_polar_max_deg: 45         # measured
      landing: half_normal            # measured; paper: gaussian per axis
      landing_sigma_m: 0.025          # measured; paper: 0.05
      speed_mps: [0.05, 0.07]         # measured Fig 2; Fig 3 data [0.02, 0.12]; paper [0.05, 0.15]
      radius_m: 0.005
      mass_kg: 0.1
      dwell_s: 0.15
  - type: skin
    rate_hz: 20                       # sampling 50 ms (paper and original)
    priority: 0
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      range: 0.2
      half_angle_deg: 50
      contact_radius: 0.01
      pressure_gain: 200
  - type: pps
    rate_hz: 20
    priority: 10
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      stimulus_radius_m: 0.005        # D to the sphere's surface
      plot_taxels: ["0"]
  - type: pps
    name: pps_offset
    rate_hz: 20
    priority: 10
    params:
      parts:
        mc: {layout: ../robots/taxel_slab/montecarlo_skin.txt, frame: slab, position: [0, 0, 0.01]}
      stimulus_radius_m: 0.005
      distance_offset_m: -0.10        # Fig 3's systematic offset
      noise_sd_m: 0.001               # measured (both figures)
      velocity_noise_sd_mps: 0.01     # measured (Fig 3)
      topic_prefix: pps_offset
      plot_taxels: ["0"]
