# The default world: ten spheres dropped onto a table, their states and contacts recorded.
name: drop
seed: 1
duration: 4.0
physics:
  time_step: 0.001
  substeps: 2
  gravity: [0, 0, -9.81]
objects:
  - name: floor
    box: {size: [4, 4, 0.1]}
    position: [0, 0, -0.05]
    motion: static
    color: [0.5, 0.5, 0.5]
  - name: table
    box: {size: [0.6, 0.6, 0.04]}
    position: [0, 0, 0.5]
    motion: static
    color: [0.55, 0.35, 0.2]
plugins:
  - type: drop
    name: dropper
    params:
      count: 10
      interval: 0.25
      zone_center: [0, 0, 1.2]
      zone_size: [0.4, 0.4, 0.1]
  - type: ground_truth
    rate_hz: 50
    priority: 10
  - type: recorder
    priority: 100
    params:
      topics: [world/bodies, stimulus/events]
