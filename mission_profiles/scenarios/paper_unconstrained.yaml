# The paper's image-in-the-loop case without side constraints (Fig. 7(b)): the iRobot Create
# drives straight at 1.1 ft/s; the vehicle hovers 0.8 m behind, 2 m above and, as in the
# constrained case, 0.6 m to the side, so that the two runs differ only by the side band.
name: paper_unconstrained
description: the paper's landing, no side band
profile: paper
seed: 1
duration_s: 30.0
platform:
  pattern: straight
  speed_mps: 0.335
  heading_deg: 0.0
vehicle:
  start: hover
  start_relative_ned_m: [-0.8, 0.6, -2.0]
  # The chase station: 0.8 m behind, 0.6 m to the side, 2 m above the pad. The profile's
  # (-1.0, 0, -1.5) puts the pad outside the 640x480, 70 deg camera's view (1 m at 1.5 m depth
  # is 305 px from the centre); from 2 m the whole pad is in view.
  chase_offset_m: [-0.8, 0.6, -2.0]
  # The paper's suggestion: the platform's travel along the image's wide (lateral) axis.
  yaw_deg: 90.0
wind:
  mean_ned_mps: [0.0, 0.0, 0.0]
  gust_std_mps: [0.0, 0.0, 0.0]
camera:
  dropouts_s: []
clutter:
  distractors: 0
constraints:
  side_band_m: null
script:
  - {command: track, at_s: 0.0}
  - {command: land, when: tracking, delay_s: 2.0}   # approach once the track is confident
