# The fast sweep: where do landings start failing? 5 to 15 m/s, 15 cases
# (run each with `companion campaign mission_profiles/scenarios/sweep_fast.yaml --seeds 20`).
# No speed limit is written here: the profile (px4_x500: 20 m/s) and the physics decide.
sweep:
  name: sweep_fast
  description: straight, circle and reverse_box at 5, 7.5, 10, 12.5 and 15 m/s
  vary:
    platform.pattern: [straight, circle, reverse_box]
    platform.speed_mps: [5.0, 7.5, 10.0, 12.5, 15.0]
  base:
    profile: px4_x500
    seed: 0
    duration_s: 90.0
    platform:
      heading_deg: 0.0
      radius_m: 40.0          # circle: 15 m/s gives 5.6 m/s² lateral
      box_length_m: 150.0     # reverse_box: legs of 150 m, spot turns
      reverse_turn: spot
    vehicle:
      start: hover
      start_relative_ned_m: [-1.0, 0.0, -4.0]
      chase_offset_m: [-1.0, 0.0, -4.0]   # the pad 95 px from the image centre: lag stays in view
      yaw_deg: 90.0
    constraints:
      side_band_m: null
    script:
      - {command: track, at_s: 0.0}
      - {command: land, when: tracking, delay_s: 3.0}
