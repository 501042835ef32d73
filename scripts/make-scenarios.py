#!/usr/bin/env python3
"""Writes the six case-study scenarios of scenarios/, and the warehouse patrol, from a compact
geometric description.

Each route is a polyline of straight legs from the start to a point inside the target; the
waypoints are spaced as evenly as the legs allow, every leg end being one. Close passes are built
from the route: gates whose pinch lies half-way between two waypoints, and chords that cut a
block's corner (a single law each), because a robot waiting for its trigger dithers around its
waypoint and so waypoints must keep away from obstacles. The script reports, for every route,
the smallest clearance of its waypoints and of the chords between them.

Usage: scripts/make-scenarios.py [--check] [OUT_DIR]   (default OUT_DIR: the scenarios/ folder)
  --check   print the clearance report only, write nothing
Pure Python 3, no third-party modules. See docs/scenarios.md for the geometry and calibration.
"""

import math
import os
import sys
import textwrap

# ---------------------------------------------------------------------------------------------
# Geometry helpers


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def seg_dist(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2))
    return math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1])


def inside(poly, p):
    c = False
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[i - 1]
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if p[0] < x:
                c = not c
    return c


def signed_dist(poly, p):
    d = min(seg_dist(p, poly[i - 1], poly[i]) for i in range(len(poly)))
    return -d if inside(poly, p) else d


def clearance(ws, p, radius=0.0):
    """Signed clearance of a disc of `radius` at p (negative: collision), and what limits it."""
    x0, x1, y0, y1 = ws["bounds"]
    best, what = min((p[0] - x0, "bounds"), (x1 - p[0], "bounds"), (p[1] - y0, "bounds"),
                     (y1 - p[1], "bounds"))
    for name, poly in ws["obstacles"]:
        d = signed_dist(poly, p)
        if d < best:
            best, what = d, name
    return best - radius, what


# ---------------------------------------------------------------------------------------------
# The case studies (DESIGN.md "Case studies to ship as scenarios"; the paper gives no geometry).

def legs_to_waypoints(start, points, n):
    """n waypoints along the polyline start -> points[0] -> ...: every point is a waypoint and
    each leg gets a share of the rest in proportion to its length (largest remainders), at least
    one, so the spacing is as even as the legs allow. A point given as (x, y, 1) ends a leg that
    is a single chord (a corner cut: no waypoint may fall inside it)."""
    pts = [start] + [tuple(p[:2]) for p in points]
    single = [len(p) > 2 for p in points]
    lengths = [math.hypot(pts[k + 1][0] - pts[k][0], pts[k + 1][1] - pts[k][1]) for k in range(len(points))]
    total = sum(lengths)
    free_n = n - sum(single)
    free_len = sum(l for l, one in zip(lengths, single) if not one)
    share = [1.0 if one else max(1.0, free_n * l / free_len) for l, one in zip(lengths, single)]
    counts = [int(x) for x in share]
    order = sorted((k for k in range(len(counts)) if not single[k]), key=lambda k: counts[k] - share[k])
    for k in order[: n - sum(counts)]:
        counts[k] += 1
    assert sum(counts) == n, "too many legs for the waypoint count"
    out = []
    for k, m in enumerate(counts):
        a, b = pts[k], pts[k + 1]
        for q in range(1, m + 1):
            out.append((a[0] + (b[0] - a[0]) * q / m, a[1] + (b[1] - a[1]) * q / m))
    return out, total


def corner_cut(corner, u, v, offset, clear):
    """The two ends of the chord that takes a route round an obstacle's convex 90-degree corner on
    the inside of its turn. The route runs at `offset` from both faces, heading u before the turn
    and v after it (unit axis vectors); the chord passes `clear` from the corner, so the robot
    comes close to the corner between two waypoints that both keep `offset` from the faces."""
    x = (corner[0] - offset * v[0] + offset * u[0], corner[1] - offset * v[1] + offset * u[1])
    p = 2 * offset - clear * math.sqrt(2)
    return (x[0] - p * u[0], x[1] - p * u[1]), (x[0] + p * v[0], x[1] + p * v[1])


def one(p):
    """Marks p as the end of a single-chord leg (see legs_to_waypoints)."""
    return (p[0], p[1], 1)


def gate_blocks(centre, clear, nw_extent, se_extent):
    """Two axis-aligned blocks whose facing corners sit `clear` either side of a route heading
    north-east (along y = x + const) at `centre`: the block north-west of the route has its
    south-east corner there, the other its north-west corner. Extents: (x_far, y_far)."""
    h = clear / math.sqrt(2)
    nw_corner = (centre[0] - h, centre[1] + h)
    se_corner = (centre[0] + h, centre[1] - h)
    nw = rect(nw_extent[0], nw_corner[1], nw_corner[0], nw_extent[1])
    se = rect(se_corner[0], se_extent[1], se_extent[0], se_corner[1])
    return nw, se


# One obstacle field for the three unicycle routes, workspace [0,10]^2. The narrow route is the
# straight diagonal from the start to the target through two gates; the gates' blocks are placed
# from its waypoints so that each gate's pinch falls half-way between two waypoints (the robot
# dithers around a waypoint while it waits for the trigger, so waypoints keep >= 0.2 m).
U_START = (1.0, 1.0)
U_TARGET = (8.7, 8.7)
U_TARGET_HALF_M = 0.12
U_OFFSET_M = 0.25        # the winding route runs this far from the faces it follows
U_GATE_CLEAR_M = 0.054   # narrow: the gates' corners are this far from the diagonal
U_CUT_CLEAR_M = 0.074    # winding: the corner-cutting chords pass this far from the corners
U_NARROW_N = 27
U_NARROW_END = (8.675, 8.675)  # narrow ends in the target's south-west quarter (see docs)
U_GATES_AFTER = (9, 18)  # narrow: the gates lie between waypoints k and k+1


def unicycle_field():
    diag, _ = legs_to_waypoints(U_START, [U_NARROW_END], U_NARROW_N)
    g = []
    for k in U_GATES_AFTER:
        a, b = diag[k - 1], diag[k]
        g.append(((a[0] + b[0]) / 2, (a[1] + b[1]) / 2))
    nw1, se1 = gate_blocks(g[0], U_GATE_CLEAR_M, (1.8, 5.2), (5.6, 2.0))
    nw2, se2 = gate_blocks(g[1], U_GATE_CLEAR_M, (4.4, 7.6), (8.0, 4.6))
    return {
        "bounds": (0.0, 10.0, 0.0, 10.0),
        "obstacles": [("block-nw1", nw1), ("block-se1", se1), ("block-nw2", nw2), ("block-se2", se2)],
    }


def unicycle_routes(ws):
    obs = dict(ws["obstacles"])
    o, c = U_OFFSET_M, U_CUT_CLEAR_M
    se1 = obs["block-se1"]
    nw2 = obs["block-nw2"]
    se1_x1, se1_y0, se1_y1 = se1[1][0], se1[0][1], se1[2][1]
    nw2_x0, nw2_y1 = nw2[0][0], nw2[2][1]
    E, N, W = (1, 0), (0, 1), (-1, 0)
    # Winding: east under block-se1, round its south-east corner, north along its east face,
    # round its north-east corner, west over it, north along block-nw2's west face, round its
    # north-west corner, east over it, then to the target.
    a1, b1 = corner_cut((se1_x1, se1_y0), E, N, o, c)
    a2, b2 = corner_cut((se1_x1, se1_y1), N, W, o, c)
    a3, b3 = corner_cut((nw2_x0, nw2_y1), N, E, o, c)
    x_up = nw2_x0 - o
    return {
        "unicycle-open": dict(
            n=26, legs=[(1.3, 7.2), (2.8, 8.7), U_TARGET],
            about="through open space: up the west side, then east along the top to the target"),
        "unicycle-narrow": dict(
            n=U_NARROW_N, legs=[U_NARROW_END],
            about="between narrow obstacles: the diagonal through the two gates formed by the "
                  "corners of block-nw1/block-se1 and block-nw2/block-se2"),
        "unicycle-winding": dict(
            n=39, legs=[(3.0, se1_y0 - o), a1, one(b1), a2, one(b2), (x_up, b2[1]), a3, one(b3),
                        (8.0, b3[1]), U_TARGET],
            about="winding around obstacles: under, round and over block-se1, then up beside and "
                  "over block-nw2, cutting their corners"),
    }


def unicycle_yaml(name, spec, ws, wps, length):
    cx, cy = U_TARGET
    h = U_TARGET_HALF_M
    heading = math.atan2(wps[0][1] - U_START[1], wps[0][0] - U_START[0])
    about = "\n".join(textwrap.wrap(f"{name}: second-order unicycle (paper Sec. VI-A), route "
                                     f"{spec['about']}.", 96, initial_indent="# ", subsequent_indent="# ",
                                     break_on_hyphens=False))
    return f"""{about}
# {len(wps)} waypoints, {length / len(wps):.3f} m apart on average along a {length:.2f} m route.
# Generated by scripts/make-scenarios.py; docs/scenarios.md gives the geometry and calibration.
name: {name}
model: unicycle
dt_s: 0.03125                 # 32 steps/s; both sensors at 16 Hz measure every 2 steps
process_noise:
  sigma_w: 0.01
sensors:
  odometry: {{sigma: 0.2, rate_hz: 16}}
  localization: {{sigma: 0.03, rate_hz: 16}}
controller:
  gains: {{k1: 1.0, k2: 2.236, k3: 1.0, k4: 2.236}}
{UNICYCLE_CONTROLLER}
workspace:
  bounds: {{x_min_m: 0, x_max_m: 10, y_min_m: 0, y_max_m: 10}}
  obstacles:
{obstacles_yaml(ws['obstacles'])}
  target: {poly_yaml(rect(cx - h, cy - h, cx + h, cy + h))}
trajectory:
  initial_state: [{fmt(U_START[0])}, {fmt(U_START[1])}, 0.0, {heading:.4f}]   # x1_m, x2_m, v_mps, theta_rad (facing waypoint 1)
  waypoints:
{waypoints_yaml(wps)}
localization_module: {{boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}}
power: {{base_w: 42.0}}
{ON_CHAIN_ABSTRACTION}
objectives: [P_targ, P_coll, E_energy]
"""


# The shipped unicycle and rover scenarios build B~_i from the on-law's surviving particles.
ON_CHAIN_ABSTRACTION = ("abstraction: {particles: 10000, seed: 1, belief: on-chain}  "
                        "# B~_i where the on-law leaves its robots (docs/validation.md)")

UNICYCLE_CONTROLLER = """  v_min_mps: 0.05
  eps_mean_m: 0.003           # trigger: the estimate within 3 mm of the waypoint ...
  eps_var: 1.0e-4             # ... and P within 1e-4 of Q_i (docs/scenarios.md: why not tighter)
  timeout_s: 150
  reach_radius_m: 0.06        # Delta t_i: the noise-free loop enters 6 cm of the waypoint"""


# The hardware case (paper Sec. VI-C): workspace [0,10] x [0,5], four blocks standing alternately
# on the top and the bottom wall, the route weaving through the corridors between them and
# cutting the corners on the inside of its six turns.
H_OFFSET_M = 0.35      # the route runs this far from the faces (corridors are twice as wide)
H_CUT_CLEAR_M = 0.125  # the corner-cutting chords pass this far from the corners
H_START = (0.6, 1.15)
H_TARGET = (9.3, 3.85)
H_TARGET_HALF_M = 0.12
H_N = 40


def hardware_field():
    o = H_OFFSET_M
    w = 1.0  # block width
    x, blocks = 2.0, []
    for k in range(4):
        low = k % 2 == 1  # standing on the bottom wall
        blocks.append((f"block-{k + 1}", rect(x, 0.0, x + w, 3.5) if low else rect(x, 1.5, x + w, 5.0)))
        x += w + 2 * o
    return {"bounds": (0.0, 10.0, 0.0, 5.0), "obstacles": blocks}


def hardware_route(ws):
    o, c = H_OFFSET_M, H_CUT_CLEAR_M
    E, N, S = (1, 0), (0, 1), (0, -1)
    b = [poly for _, poly in ws["obstacles"]]
    legs = []
    # (corner, heading before, heading after) of the six turns, in order.
    turns = [((b[0][1][0], 1.5), E, N), ((b[1][0][0], 3.5), N, E), ((b[1][1][0], 3.5), E, S),
             ((b[2][0][0], 1.5), S, E), ((b[2][1][0], 1.5), E, N), ((b[3][0][0], 3.5), N, E)]
    for corner, u, v in turns:
        a, b_end = corner_cut(corner, u, v, o, c)
        legs += [a, (b_end[0], b_end[1], 1)]
    legs.append(H_TARGET)
    return legs


HARDWARE_VARIANTS = {
    # name: (localization rate, base power, the computer)
    "hardware-ipc": (10, 44.0, "IPC (i3 barebone): localization processed at 10 Hz, base power 44 W"),
    "hardware-ipc2": (16, 42.0, "IPC2 (i5 barebone): localization processed at 16 Hz, base power 42 W"),
}

HARDWARE_CONTROLLER = """  lqr: {q: 10.0, r: 1.0}       # closed-loop poles near -3.2 1/s
  eps_mean_m: 0.0072          # trigger: the estimate within 7.2 mm of the waypoint ...
  eps_var: 1.0e-4             # ... and P within 1e-4 m^2 of Q (exact Kalman: always, once on)
  timeout_s: 60
  reach_radius_m: 0.0004      # Delta t_i: the noise-free loop has settled to 0.4 mm"""


def hardware_yaml(name, ws, wps, length):
    rate, base, about = HARDWARE_VARIANTS[name]
    cx, cy = H_TARGET
    h = H_TARGET_HALF_M
    return f"""# {name}: the linear 2-D robot of the paper's hardware comparison (Sec. VI-C) with the
# {about}.
# The two hardware scenarios differ only in those two figures. {len(wps)} waypoints,
# {length / len(wps):.3f} m apart on average along a {length:.2f} m route that weaves between four blocks.
# Generated by scripts/make-scenarios.py; docs/scenarios.md gives the geometry and calibration.
name: {name}
model: linear2d
dt_s: 0.0125                  # 80 steps/s: odometry every 4 steps, localization every {80 // rate}
process_noise:
  sigma_w: 0.07
sensors:
  odometry: {{sigma: 0.2, rate_hz: 20}}
  localization: {{sigma: 0.03, rate_hz: {rate}}}
controller:
{HARDWARE_CONTROLLER}
workspace:
  bounds: {{x_min_m: 0, x_max_m: 10, y_min_m: 0, y_max_m: 5}}
  obstacles:
{obstacles_yaml(ws['obstacles'])}
  target: {poly_yaml(rect(cx - h, cy - h, cx + h, cy + h))}
trajectory:
  initial_state: [{fmt(H_START[0])}, {fmt(H_START[1])}]   # x1_m, x2_m
  waypoints:
{waypoints_yaml(wps)}
localization_module: {{boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}}
power: {{base_w: {base}}}
abstraction: {{particles: 10000, seed: 1}}
objectives: [P_targ, P_coll, E_energy, E_duration]
"""


# The rover (paper Sec. VI-B): a 10 m x 6 m meeting room, entrance in the west wall, exit in the
# east wall, furniture between them. The collision check inflates every obstacle (and the walls)
# by the footprint's circumradius, about 0.60 m, so the route keeps its centre at least 0.9 m
# from the furniture.
R_START = (1.3, 1.3)
R_TARGET = (8.7, 4.7)
R_TARGET_HALF_M = 0.15
R_N = 20
R_OBSTACLES = [
    ("table-a", rect(2.8, 2.6, 4.0, 6.0)),
    ("cabinet", rect(6.4, 0.0, 7.6, 2.2)),
    ("table-b", rect(6.0, 5.0, 7.0, 6.0)),
]
R_LEGS = [(5.2, 1.3), (5.2, 3.6), (8.7, 3.6), R_TARGET]

ROVER_CONTROLLER = """  gains: {k1: 1.0, k2: 2.236, k3: 1.0, k4: 2.236}
  v_min_mps: 0.05
  eps_mean_m: 0.05            # trigger: the estimate within 5 cm of the waypoint ...
  eps_var: 1.0e-4             # ... and P within 1e-4 of Q_i
  timeout_s: 60
  reach_radius_m: 0.03        # Delta t_i: the noise-free loop enters 3 cm of the waypoint"""


def rover_yaml(ws, wps, length):
    cx, cy = R_TARGET
    h = R_TARGET_HALF_M
    heading = math.atan2(wps[0][1] - R_START[1], wps[0][0] - R_START[0])
    return f"""# rover: the planetary rover of the paper's deployment (Sec. VI-B) crossing a 10 m x 6 m meeting
# room from the entrance (west) to the exit (east) between the furniture. {len(wps)} waypoints,
# {length / len(wps):.3f} m apart on average along a {length:.2f} m route.
# Generated by scripts/make-scenarios.py; docs/scenarios.md gives the geometry and calibration.
name: rover
model: rover
dt_s: 0.05                    # 20 steps/s; both sensors at 4 Hz measure every 5 steps
process_noise:
  sigma_w: 0.1
sensors:
  odometry: {{sigma: 0.1, rate_hz: 4}}
  localization: {{sigma: 0.01, rate_hz: 4}}
controller:
{ROVER_CONTROLLER}
rover: {{max_speed_mps: 0.5, max_turn_rate_radps: 1.0, max_accel_mps2: 0.5, footprint_length_m: 0.9, footprint_width_m: 0.8}}
workspace:
  bounds: {{x_min_m: 0, x_max_m: 10, y_min_m: 0, y_max_m: 6}}
  obstacles:
{obstacles_yaml(ws['obstacles'])}
  target: {poly_yaml(rect(cx - h, cy - h, cx + h, cy + h))}
trajectory:
  initial_state: [{fmt(R_START[0])}, {fmt(R_START[1])}, 0.0, {heading:.4f}]   # x1_m, x2_m, v_mps, theta_rad (facing waypoint 1)
  waypoints:
{waypoints_yaml(wps)}
localization_module: {{boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}}
power: {{base_w: 40.0}}
{ON_CHAIN_ABSTRACTION}
objectives: [P_targ, P_coll, E_energy]
"""


# The warehouse patrol (a unicycle like the paper's Sec. VI-A, on a longer route): a 30 m x 20 m
# floor with nine shelf racks in a row, standing north-south, the eight aisles between them
# W_AISLE_M wide, and cross aisles at both ends. The route starts at the loading dock (south-west),
# runs up aisle 1, across the north end of rack 1, down aisle 2, across the south end of rack 2,
# ... down aisle 8, and east along the dock to the charger (the target). It keeps to the middle
# of every aisle and rounds every rack end by a corner-cutting chord (`corner_cut`); the racks,
# not single corners, are what make the patrol hard for a robot without localization.
W_BOUNDS = (0.0, 30.0, 0.0, 20.0)
W_RACKS = 9
W_RACK_X0_M = 4.0        # west face of the first rack
W_RACK_DEPTH_M = 1.0     # a back-to-back pair of shelves
W_RACK_Y_M = (3.0, 17.0)  # the racks' south and north ends: 3 m cross aisles at both walls
W_AISLE_M = 1.4          # between two racks; the route runs in the middle
W_CUT_CLEAR_M = 0.7      # the corner chords pass this far from the rack corners
W_START = (2.0, 2.3)
W_TARGET = (27.0, 2.3)
W_TARGET_HALF_M = 0.12
W_N = 300
# Calibrated so that a robot without localization rarely gets far down an aisle while one with it
# passes them all (docs/scenarios.md): ten times the process noise of the paper's unicycle, and
# an odometry that carries almost no position information, so the off-belief drifts into the
# racks within about 20 waypoints; the triggers are looser than the other unicycles' 3 mm, which
# an estimate this noisy rarely meets before the timeout.
W_SIGMA_W = 0.1
W_ODOMETRY_SIGMA = 8.0
W_LOCALIZATION_SIGMA = 0.03
W_EPS_MEAN_M = 0.03
W_EPS_VAR = 1.0e-3


def warehouse_field():
    pitch = W_RACK_DEPTH_M + W_AISLE_M
    y0, y1 = W_RACK_Y_M
    racks = [(f"rack-{k}", rect(W_RACK_X0_M + k * pitch, y0, W_RACK_X0_M + k * pitch + W_RACK_DEPTH_M, y1))
             for k in range(W_RACKS)]
    return {"bounds": W_BOUNDS, "obstacles": racks}


def warehouse_route(ws):
    o, c = W_AISLE_M / 2, W_CUT_CLEAR_M
    E, N, S = (1, 0), (0, 1), (0, -1)
    racks = [poly for _, poly in ws["obstacles"]]
    legs = []

    def turn(corner, u, v):
        a, b = corner_cut(corner, u, v, o, c)
        legs.extend([a, one(b)])

    # East along the dock under rack 0, north into aisle 1 round rack 0's south-east corner.
    turn(racks[0][1], E, N)
    for k in range(1, W_RACKS):
        r = racks[k]
        if k % 2 == 1:  # up aisle k, over rack k's north end, down aisle k+1
            turn(r[3], N, E)
            turn(r[2], E, S)
        else:           # down aisle k, under rack k's south end, up aisle k+1
            turn(r[0], S, E)
            turn(r[1], E, N)
    # The last turn is not taken: down the last aisle, round the last rack's south-west corner and
    # east along the dock to the charger.
    legs = legs[:-2]
    legs.append(W_TARGET)
    return legs


def warehouse_yaml(ws, wps, length):
    cx, cy = W_TARGET
    h = W_TARGET_HALF_M
    heading = math.atan2(wps[0][1] - W_START[1], wps[0][0] - W_START[0])
    x0, x1, y0, y1 = ws["bounds"]
    n_aisles = len(ws["obstacles"]) - 1
    about = "\n".join(textwrap.wrap(
        f"warehouse-patrol: second-order unicycle (paper Sec. VI-A), route patrolling a "
        f"{x1 - x0:g} m x {y1 - y0:g} m warehouse: from the loading dock up and down the "
        f"{n_aisles} aisles ({W_AISLE_M:g} m wide) between {len(ws['obstacles'])} shelf racks, "
        f"rounding the rack ends, then along the dock to the charger.",
        96, initial_indent="# ", subsequent_indent="# ", break_on_hyphens=False))
    return f"""{about}
# {len(wps)} waypoints, {length / len(wps):.3f} m apart on average along a {length:.2f} m route.
# Generated by scripts/make-scenarios.py; docs/scenarios.md gives the geometry and calibration.
name: warehouse-patrol
model: unicycle
dt_s: 0.03125                 # 32 steps/s; both sensors at 16 Hz measure every 2 steps
process_noise:
  sigma_w: {fmt(W_SIGMA_W)}
sensors:
  odometry: {{sigma: {fmt(W_ODOMETRY_SIGMA)}, rate_hz: 16}}
  localization: {{sigma: {fmt(W_LOCALIZATION_SIGMA)}, rate_hz: 16}}
controller:
  gains: {{k1: 1.0, k2: 2.236, k3: 1.0, k4: 2.236}}
  v_min_mps: 0.05
{"  eps_mean_m: " + fmt(W_EPS_MEAN_M):<30}# trigger: the estimate within {W_EPS_MEAN_M * 100:g} cm of the waypoint ...
{"  eps_var: " + sci(W_EPS_VAR):<30}# ... and P within {sci(W_EPS_VAR)} of Q_i
  timeout_s: 150
  reach_radius_m: 0.06        # Delta t_i: the noise-free loop enters 6 cm of the waypoint
workspace:
  bounds: {{x_min_m: {x0:g}, x_max_m: {x1:g}, y_min_m: {y0:g}, y_max_m: {y1:g}}}
  obstacles:
{obstacles_yaml(ws['obstacles'])}
  target: {poly_yaml(rect(cx - h, cy - h, cx + h, cy + h))}
trajectory:
  initial_state: [{fmt(W_START[0])}, {fmt(W_START[1])}, 0.0, {heading:.4f}]   # x1_m, x2_m, v_mps, theta_rad (facing waypoint 1)
  waypoints:
{waypoints_yaml(wps)}
localization_module: {{boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}}
power: {{base_w: 42.0}}
{WAREHOUSE_ABSTRACTION}
objectives: [P_targ, P_coll, E_energy]
"""


# 300 waypoints: the abstraction builds each diagonal only while its off-belief keeps at least
# window_epsilon of its particles (docs/scenarios.md, "The warehouse patrol").
WAREHOUSE_ABSTRACTION = ("abstraction: {particles: 10000, seed: 1, belief: on-chain, window: auto, "
                         "window_epsilon: 1.0e-3}")


# ---------------------------------------------------------------------------------------------
# YAML text


def fmt(v):
    s = f"{v:.3f}".rstrip("0")
    return s + "0" if s.endswith(".") else s


def sci(v):
    """1.0e-3 style, as the other scenarios write eps_var."""
    m, e = f"{v:.1e}".split("e")
    return f"{m}e{int(e)}"


def poly_yaml(poly):
    return "[" + ", ".join(f"[{fmt(x)}, {fmt(y)}]" for x, y in poly) + "]"


def obstacles_yaml(obstacles):
    return "\n".join(f"    - name: {name}\n      polygon: {poly_yaml(poly)}" for name, poly in obstacles)


def waypoints_yaml(wps, per_line=5):
    """One flow-style YAML list, `per_line` waypoints to a line."""
    items = [f"[{fmt(x)}, {fmt(y)}]" for x, y in wps]
    lines = [", ".join(items[k:k + per_line]) for k in range(0, len(items), per_line)]
    return "    [" + ",\n     ".join(lines) + "]"


# ---------------------------------------------------------------------------------------------


def report(name, ws, start, wps, radius=0.0):
    """Clearance of the waypoints and of the chords between them (the noise-free path of a law
    that starts at rest at one waypoint is the straight chord to the next)."""
    worst_wp = min((clearance(ws, p, radius)[0], k + 1) for k, p in enumerate(wps))
    worst = (1e9, "", 0)
    pts = [start] + list(wps)
    for k in range(len(wps)):
        a, b = pts[k], pts[k + 1]
        m = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.002))
        for q in range(m + 1):
            p = (a[0] + (b[0] - a[0]) * q / m, a[1] + (b[1] - a[1]) * q / m)
            c, what = clearance(ws, p, radius)
            if c < worst[0]:
                worst = (c, what, k + 1)
    print(f"{name}: {len(wps)} waypoints; min waypoint clearance {worst_wp[0]:.3f} m (waypoint "
          f"{worst_wp[1]}); min chord clearance {worst[0]:.3f} m ({worst[1]}, law {worst[2]})")


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if not a.startswith("--")]
    out_dir = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios")
    files = {}
    ws = unicycle_field()
    for name, spec in unicycle_routes(ws).items():
        wps, length = legs_to_waypoints(U_START, spec["legs"], spec["n"])
        report(name, ws, U_START, wps)
        files[name] = unicycle_yaml(name, spec, ws, wps, length)
    ws = hardware_field()
    wps, length = legs_to_waypoints(H_START, hardware_route(ws), H_N)
    report("hardware", ws, H_START, wps)
    for name in HARDWARE_VARIANTS:
        files[name] = hardware_yaml(name, ws, wps, length)
    ws = {"bounds": (0.0, 10.0, 0.0, 6.0), "obstacles": R_OBSTACLES}
    wps, length = legs_to_waypoints(R_START, R_LEGS, R_N)
    report("rover", ws, R_START, wps, radius=math.hypot(0.9, 0.8) / 2)
    files["rover"] = rover_yaml(ws, wps, length)
    ws = warehouse_field()
    wps, length = legs_to_waypoints(W_START, warehouse_route(ws), W_N)
    report("warehouse-patrol", ws, W_START, wps)
    files["warehouse-patrol"] = warehouse_yaml(ws, wps, length)
    if check:
        return 0
    for name, text in files.items():
        with open(os.path.join(out_dir, name + ".yaml"), "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
