# An example of the rest of the format: a ground start with the whole operator script, wind
# with gusts, camera latency and two dropouts (one during the approach), and pad-like clutter.
name: ground_start_gusty
description: take off beside the platform, chase it and land in gusty wind with frame dropouts
profile: paper
seed: 7
duration_s: 60.0
platform:
  pattern: reverse_box
  speed_mps: 0.335
  heading_deg: 30.0
  box_length_m: 6.0
  reverse_turn: spot
vehicle:
  start: ground
  start_relative_ned_m: [-1.5, 1.0, 0.0]   # on the ground beside the platform
  chase_offset_m: [-0.8, 0.0, -2.0]
  yaw_deg: 120.0
wind:
  mean_ned_mps: [0.5, -0.3, 0.0]
  gust_std_mps: [0.3, 0.3, 0.1]
camera:
  latency_s: 0.03
  dropouts_s: [[12.0, 12.4], [20.0, 20.3]]
clutter:
  distractors: 3
script:
  - {command: arm, at_s: 0.5}
  - {command: takeoff, at_s: 1.0}
  - {command: track, when: hover, delay_s: 1.0}
  - {command: land, when: tracking, delay_s: 4.0}
