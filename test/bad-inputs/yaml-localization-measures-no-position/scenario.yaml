# tiny: a five-waypoint unicycle run past one obstacle, for quick runs and the test suite.
name: tiny
model: unicycle
dt_s: 0.03125                 # 32 steps/s; sensors at 16 Hz measure every 2 steps
process_noise:
  sigma_w: 0.01
sensors:
  odometry: {sigma: 0.2, rate_hz: 16}
  localization: {sigma: 0.03, rate_hz: 16, measures: [v, theta]}
controller:
  gains: {k1: 1.0, k2: 2.236, k3: 1.0, k4: 2.236}
  v_min_mps: 0.05
  eps_mean_m: 0.05
  eps_var: 1.0e-4
  timeout_s: 60
  reach_radius_m: 0.1
workspace:
  bounds: {x_min_m: 0, x_max_m: 10, y_min_m: 0, y_max_m: 10}
  obstacles:
    - name: block
      polygon: [[2.8, 1.3], [3.7, 1.3], [3.7, 2.15], [2.8, 2.15]]
  target: [[5.75, 4.15], [6.45, 4.15], [6.45, 4.85], [5.75, 4.85]]
trajectory:
  initial_state: [1.0, 1.0, 0.0, 0.0]   # x1_m, x2_m, v_mps, theta_rad
  waypoints: [[2.0, 1.6], [3.0, 2.4], [4.0, 3.0], [5.0, 3.6], [6.1, 4.5]]
localization_module: {boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}
power: {base_w: 42.0}
abstraction: {particles: 2000, seed: 1}
objectives: [P_targ, P_coll, E_energy]
