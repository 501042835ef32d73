# delivery-rover: an outdoor delivery rover crossing a campus from the west gate to a drop-off
# point in the east, 22 m. Its route has open stretches (a plaza around a fountain, a lawn) and
# two tight passages (a 1.72 m alley between two buildings, a 2.6 m gate), where its 0.9 m x 0.8 m
# footprint (a 0.60 m circumradius) leaves 0.26 m and 0.70 m on each side.
# Two localization modules: a cheap, coarse GNSS that measures position only, and an expensive,
# precise lidar localization that measures position and heading. Its wheel odometry measures speed
# and heading only, so with both modules off the position is dead reckoned and drifts.
name: delivery-rover
model: rover
dt_s: 0.05                    # 20 steps/s; every sensor at 10 Hz measures every 2 steps
process_noise:
  sigma_w: 0.05
sensors:
  odometry: {sigma: [0.05, 0.02], rate_hz: 10, measures: [v, theta]}   # wheel encoders and a gyro
  gnss: {sigma: 0.1, rate_hz: 10, measures: [x1, x2]}                  # a cheap GNSS receiver
  lidar: {sigma: [0.02, 0.02, 0.01], rate_hz: 10, measures: [x1, x2, theta]}  # scan matching on a map
controller:
  gains: {k1: 1.0, k2: 2.236, k3: 1.0, k4: 2.236}
  v_min_mps: 0.05
  eps_mean_m: 0.05
  eps_var: 1.0e-4
  timeout_s: 60
  reach_radius_m: 0.03
rover: {max_speed_mps: 0.5, max_turn_rate_radps: 1.0, max_accel_mps2: 0.5, footprint_length_m: 0.9, footprint_width_m: 0.8}
workspace:
  bounds: {x_min_m: 0, x_max_m: 24, y_min_m: 0, y_max_m: 12}
  obstacles:
    - name: fountain
      polygon: [[4.5, 4.0], [6.5, 4.0], [6.5, 6.0], [4.5, 6.0]]
    - name: library
      polygon: [[9.5, 6.86], [12.5, 6.86], [12.5, 12.0], [9.5, 12.0]]
    - name: canteen
      polygon: [[9.5, 0.0], [12.5, 0.0], [12.5, 5.14], [9.5, 5.14]]
    - name: gate-north
      polygon: [[19.0, 7.3], [20.0, 7.3], [20.0, 12.0], [19.0, 12.0]]
    - name: gate-south
      polygon: [[19.0, 0.0], [20.0, 0.0], [20.0, 4.7], [19.0, 4.7]]
  target: [[22.2, 5.6], [22.8, 5.6], [22.8, 6.4], [22.2, 6.4]]
trajectory:
  initial_state: [1.5, 6.0, 0.0, 0.0]   # x1_m, x2_m, v_mps, theta_rad
  waypoints:
    [[2.5, 6.5], [3.5, 7.3], [4.5, 7.8], [5.5, 7.8], [6.5, 7.8], [7.5, 7.3], [8.5, 6.3],
     [9.5, 6.0], [10.5, 6.0], [11.5, 6.0], [12.5, 6.0], [13.5, 6.0], [14.5, 6.0], [15.5, 6.0],
     [16.5, 6.0], [17.5, 6.0], [18.5, 6.0], [19.5, 6.0], [20.5, 6.0], [21.5, 6.0], [22.5, 6.0]]
# Each module lists the odometry too: while a module is on its measurements are fused with the
# wheels' (one measurement of every component a sensor of the module measures).
localization_modules:
  - {name: gnss, sensors: [gnss, odometry], boot_time_s: 1.0, boot_energy_j: 1.0, on_power_w: 1.5}
  - {name: lidar, sensors: [lidar, odometry], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 12.0}
power: {base_w: 40.0}
abstraction: {particles: 5000, seed: 1, belief: on-chain}
objectives: [P_targ, P_coll, E_energy]
