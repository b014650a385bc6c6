# A typical ArduPilot Copter "x" quadrotor (2 kg, 10" props), flown in GUIDED mode via pymavlink.
name: ardupilot_quad
description: 2 kg x quad, ArduPilot GUIDED, 1 m pad on a vehicle's roof
airframe:
  mass_kg: 2.0
  arm_length_m: 0.25
  inertia_kgm2: [0.022, 0.022, 0.042]
  k_f_n_per_rad2ps2: 9.0e-6
  k_m_nm_per_rad2ps2: 1.5e-7
  motor_time_constant_s: 0.015
  rotor_speed_min_radps: 100.0
  rotor_speed_max_radps: 1000.0
  configuration: x
  linear_drag_n_per_mps: [0.2, 0.2, 0.2]
camera:
  width_px: 640
  height_px: 480
  fov_x_deg: 80.0
  mount_position_body_m: [0.05, 0.0, 0.08]
  rate_hz: 50.0
  latency_s: 0.05
pad:
  size_m: 1.0
  pattern: h_circle
  platform_height_m: 1.0
  platform_length_m: 2.0
  platform_width_m: 1.8
target:
  expected_speed_mps: 2.0
  speed_known: false
  max_speed_mps: 20.0
tracker:
  model: turn_rate
planner:
  constraints:
    max_descent_mps: 0.6
control:
  chase_kp: [1.2, 1.2, 1.5]
  chase_kd: [1.8, 1.8, 2.0]
  chase_ki: [0.1, 0.1, 0.2]
  attitude_kp: [1000.0, 1000.0, 600.0]
  attitude_kd: [100.0, 100.0, 270.0]
  chase_offset_m: [-3.0, 0.0, -4.0]
safety:
  max_tilt_deg: 35.0
  max_horizontal_accel_mps2: 6.0
  max_vertical_accel_mps2: 3.0
  max_horizontal_speed_mps: 20.0
  max_descent_mps: 1.5
  touchdown_max_offset_m: 0.3
autopilot:
  kind: ardupilot
  connection: udpin://0.0.0.0:14550
  setpoint: acceleration
