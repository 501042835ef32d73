# Bad-input corpus: one folder per case (inputs), run by test/reliability/bad_inputs_test.cpp.
# args: the command line; {case} is a scratch copy of the case folder, {out} a fresh output
# directory. exit: the expected exit code. stderr: substrings the message must contain (file,
# line or field, what was expected). parser cases feed `file` to one PRISM file parser.
- name: yaml-unclosed-bracket
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, YAML syntax error]
- name: yaml-bad-indentation
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, YAML]
- name: yaml-top-level-list
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':1:', expected a scenario]
- name: yaml-empty-file
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, expected a scenario]
- name: yaml-wrong-type-dt
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':4:', field 'dt_s', expected a number]
- name: yaml-wrong-type-sensors
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':8:', sensors.odometry, expected a mapping]
- name: yaml-missing-model
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, field 'model', missing (required)]
- name: yaml-missing-target
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, workspace.target, missing (required)]
- name: yaml-missing-boot-energy
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, localization_module.boot_energy_j, missing (required)]
- name: yaml-unknown-top-key
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':30:', field 'colour', unknown key; expected one of]
- name: yaml-unknown-nested-key
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':6:', process_noise.sigma_W, 'unknown key; expected one of: sigma_w']
- name: yaml-unknown-model
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':3:', field 'model', 'expected one of unicycle, linear2d, rover']
- name: yaml-negative-dt
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':4:', field 'dt_s', expected a positive number]
- name: yaml-nan
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':6:', process_noise.sigma_w, expected a finite number]
- name: yaml-infinity
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':27:', power.base_w, expected a finite number]
- name: yaml-number-overflow
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':14:', controller.eps_var, expected a number]
- name: yaml-dt-above-sensor-period
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':4:', field 'dt_s', smaller than the odometry sensor period]
- name: yaml-zero-rate
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':8:', sensors.odometry.rate_hz, expected a positive number]
- name: yaml-bounds-inverted
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':18:', workspace.bounds.x_max_m, expected x_max_m > x_min_m]
- name: yaml-workspace-huge
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':18:', workspace.bounds, at most 10^6 m^2]
- name: yaml-polygon-degenerate
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':22:', workspace.target, degenerate polygon (zero area)]
- name: yaml-polygon-self-intersecting
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':21:', 'workspace.obstacles[0].polygon', self-intersecting polygon; expected a simple polygon]
- name: yaml-polygon-two-points
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':21:', 'workspace.obstacles[0].polygon', at least 3 vertices]
- name: yaml-point-three-coordinates
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':25:', 'trajectory.waypoints[0]', 'expected a point [x_m, y_m]']
- name: yaml-empty-waypoints
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':25:', trajectory.waypoints, expected a non-empty list of waypoints]
- name: yaml-waypoint-in-obstacle
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':25:', 'trajectory.waypoints[1]', waypoint 2 collides, "inside obstacle workspace.obstacles[0] 'block' (line 20)"]
- name: yaml-waypoint-in-unnamed-obstacle
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', 'trajectory.waypoints[3]', 'waypoint 4 collides: inside obstacle workspace.obstacles[2] (line 24)']
- name: yaml-target-misses-last-waypoint
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':22:', workspace.target, contain the last waypoint]
- name: yaml-initial-state-short
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':24:', trajectory.initial_state, expected the full state]
- name: yaml-huge-particles
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.particles, expected at most 4294967295]
- name: yaml-zero-particles
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.particles, expected a positive integer]
- name: yaml-fractional-particles
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.particles, 'expected a positive integer, got ''20.5''']
- name: yaml-negative-seed
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.seed, expected a non-negative integer]
- name: yaml-unknown-covariance
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.covariance, 'expected per-particle or shared; got ''per_particle''']
- name: yaml-unknown-belief
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.belief, 'expected nominal or on-chain; got ''reset''']
- name: yaml-objective-unknown
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':29:', 'objectives[1]', 'expected one of P_targ, P_coll, E_energy']
- name: yaml-objective-duplicate
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':29:', 'objectives[1]', duplicate objective P_targ]
- name: yaml-objective-single
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':29:', field 'objectives', expected 2 to 4 objectives]
- name: yaml-rover-block-wrong-model
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':30:', field 'rover', 'only allowed with model: rover']
- name: yaml-polygon-too-many-vertices
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':21:', 'workspace.obstacles[0].polygon', a polygon of 1500 vertices, expected at most 1000]
- name: yaml-workspace-too-many-vertices
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':18:', field 'workspace', 2404 polygon vertices in all, expected at most 2000]
- name: yaml-name-with-newline
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':2:', field 'name', a control character, 'tiny\x0amodule evil', one line of printable characters]
- name: yaml-obstacle-name-with-tab
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':20:', 'workspace.obstacles[0].name', a control character]
- name: yaml-power-huge
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':27:', power.base_w, expected at most 10^5 W]
- name: yaml-timeout-too-many-steps
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':15:', controller.timeout_s, expected at most 10^6 integration steps]
- name: cli-scenario-not-a-regular-file
  args: [abstract, /dev/zero, -o, '{out}', -q]
  exit: 2
  stderr: [/dev/zero, not a regular file, expected a scenario YAML file]
- name: cli-scenario-is-a-directory
  args: [abstract, '{case}', -o, '{out}', -q]
  exit: 2
  stderr: [not a regular file]
- name: cli-runs-negative
  args: [run, '{case}/scenario.yaml', -o, '{out}', -q, --runs, '-1']
  exit: 2
  stderr: [field '--runs', expected a non-negative integer, got '-1']
- name: cli-seed-negative
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --seed, '-1']
  exit: 2
  stderr: [field '--seed', expected a non-negative integer, got '-1']
- name: cli-threads-negative
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --threads, '-1']
  exit: 2
  stderr: [field '--threads', expected a non-negative integer]
- name: cli-particles-negative
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, '--particles=-5']
  exit: 2
  stderr: [field '--particles', expected a non-negative integer, got '-5']
- name: cli-threads-too-many
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --threads, '200000']
  exit: 2
  stderr: [field '--threads', expected at most 1024 worker threads, got 200000]
- name: cli-max-memory-negative
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --max-memory, '-1']
  exit: 2
  stderr: [field '--max-memory', expected a number of MiB >= 0]
- name: cli-tolerance-not-finite
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q, --min-p-targ, nan]
  exit: 2
  stderr: [field '--min-p-targ', expected a finite number]
- name: schedule-front-negative-tolerance
  args: [schedule, '{case}', --vertex, '1']
  exit: 2
  stderr: [pareto.json, field 'tolerance', 'expected a number in (0, 0.01), got -1e-09']
- name: cli-particles-over-memory-cap
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --particles, '4000000000', --max-memory, '64']
  exit: 2
  stderr: ['command line: field ''--particles''', 'above the memory cap of 64 MiB, mostly for 4000000000 particles per belief x', fewer particles, --max-memory]
- name: cli-waypoints-over-memory-cap
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --max-memory, '512', -j, '2']
  exit: 2
  stderr: ['scenario.yaml: field ''trajectory.waypoints''', 'about 3820 MiB needed, above the memory cap of 512 MiB, mostly for the 2003004 states of 2000 waypoints', '0 MiB for 10 particles per belief x 2 threads', expected fewer waypoints]
- name: cli-particles-zero
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --particles, '0']
  exit: 2
  stderr: [field '--particles', 'expected at least 1 particle per belief, got 0']
- name: mdp-json-index-wraps
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, "field 'states[3].i'", 'expected an integer from -1 to 100000, got 4294967298']
- name: pareto-json-version-wraps
  args: [schedule, '{case}', --vertex, '1']
  exit: 2
  stderr: [pareto.json, field 'version', 'expected an integer from 1 to 2, got 4294967298']
- name: explicit-index-beyond-64-bits
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:4:', the target state 18446744073709551618 is out of range]
- name: output-schedule-over-its-mdp
  args: [schedule, '{case}', --vertex, '1', -o, '{case}/mdp.json']
  exit: 2
  stderr: [field '-o', '/mdp.json would write the schedule over the MDP this command reads']
- name: output-abstract-over-its-scenario
  args: [abstract, '{case}/mdp.json', -o, '{case}', -q]
  exit: 2
  stderr: [field '-o', 'would write mdp.json (an output of this command) over the scenario this command reads']
- name: cli-unknown-command
  args: [abstrct, '{out}']
  exit: 2
  stderr: [unknown command 'abstrct']
- name: cli-missing-output
  args: [abstract, '{case}/scenario.yaml', -q]
  exit: 2
  stderr: [-o]
- name: cli-unknown-option
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', --colour]
  exit: 2
  stderr: [colour]
- name: cli-particles-not-a-number
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', --particles, many]
  exit: 2
  stderr: [particles, many]
- name: cli-missing-scenario-file
  args: [abstract, '{case}/nothing.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [nothing.yaml]
- name: cli-pareto-one-objective
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q, --objectives, P_targ]
  exit: 2
  stderr: [objectives, 2 to 4]
- name: cli-pareto-unknown-objective
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q, --objectives, 'P_targ,P_boom']
  exit: 2
  stderr: [objectives, P_boom]
- name: mdp-json-syntax
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, not valid JSON]
- name: mdp-json-wrong-format
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, field 'format', expected "tradeoff-mdp"]
- name: mdp-json-missing-states
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, states, missing]
- name: mdp-json-wrong-type
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, field 'waypoints', expected an integer]
- name: mdp-json-unknown-target
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[0].transitions[0][0]', does not exist]
- name: mdp-json-count-exceeds
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[0].transitions[0][1]', exceeds the particle count]
- name: mdp-json-unknown-action
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[0].action', 'expected on, off, sbo, end or stay']
- name: mdp-json-nonfinite-energy
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, not valid JSON, 1e999]
- name: mdp-json-deep-nesting
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, nested deeper than 32 levels]
- name: mdp-json-two-on-choices
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[1]', a second on choice at s_0^0]
- name: mdp-json-end-at-initial
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[0]', action end is not offered at s_0^0, 'expected one of on, off']
- name: mdp-json-stay-at-initial
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[0]', action stay is not offered at s_0^0]
- name: mdp-json-on-before-boot
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[1].choices[0]', action on is not offered at s_1^0, 'expected one of off, sbo']
- name: mdp-json-cycle-to-initial
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[1].choices[1].transitions[0]', off at s_1^0 goes to s_0^0, expected s_2^0 or coll]
- name: mdp-json-decision-self-loop
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[2].choices[1].transitions[0]', off at s_1^1 goes to s_1^1]
- name: mdp-json-absorbing-transition
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[21].choices[0]', coll is absorbing, loop back to it]
- name: mdp-json-absorbing-reward
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[22].choices[0]', energy_j is not 0, no cost on stay]
- name: mdp-json-huge-energy
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[0].choices[1]', energy_j is above 10^12]
- name: mdp-json-negative-duration
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[2].choices[0]', duration_s is negative]
- name: mdp-json-general-cycle
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[3]', a cycle through state 3 and state 1, expected an acyclic MDP]
- name: explicit-bad-header
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:2:', expected the header]
- name: explicit-row-not-summing
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:', sum]
- name: explicit-unknown-target
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:3:', transition to unknown state 99999]
- name: explicit-malformed-row
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:3:', 'expected "source choice target probability [action]"']
- name: explicit-missing-lab
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: [model.lab, cannot open]
- name: explicit-lab-no-init
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.lab:', init]
- name: explicit-negative-reward
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model-duration.trew:', negative reward]
- name: explicit-huge-state-count
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: ['model.tra:2:', state 1 has no transition (a deadlock)]
- name: explicit-missing-trew
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: [model-energy.trew, no reward file next to, model.tra, model1.trew]
- name: explicit-over-memory-cap
  args: [pareto, '{case}/model.tra', -o, '{out}', -q, --max-memory, '0.05']
  exit: 2
  stderr: ['model.tra:', 'above the memory cap of 0.05 MiB (--max-memory)', the model read up to this line]
- name: explicit-no-energy-reward
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: [model.tra, E_energy needs the reward structure "energy", no .trew file]
- name: explicit-decision-self-loop
  args: [pareto, '{case}/model.tra', -o, '{out}', -q]
  exit: 2
  stderr: [model.tra, 'state 0 choice 1', a self-loop at state 0]
- name: schedule-bad-header
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':1:', field 'header', 'expected "i,j,on,off,sbo,end"']
- name: schedule-not-a-number
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', field 'on', expected a number]
- name: schedule-not-summing
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', probabilities sum to]
- name: schedule-j-above-i
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', field 'j', expected j <= i]
- name: schedule-duplicate-row
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', listed twice]
- name: schedule-too-few-columns
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', expected 6 comma-separated values]
- name: schedule-probability-out-of-range
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':4:', 'expected a probability in [0, 1]']
- name: schedule-wrong-waypoints
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, field 'i', 'the schedule has 1 decision points, the MDP 5']
- name: schedule-empty
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, field 'header', empty file]
- name: schedule-huge-index
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, field 'rows', 'no row for i=0, j=0', every 0 <= j <= i <= 100000 is needed]
- name: schedule-sbo-at-start
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':2:', field 'sbo', 'row i=0, j=0 gives probability 1 to sbo', s_0^0 does not offer, 'it offers on, off']
- name: schedule-on-at-last-waypoint
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':17:', field 'on', s_5^0 does not offer, it offers end]
- name: schedule-on-before-boot
  args: [simulate, '{case}', --schedule, '{case}/schedule.csv', -R, '10', -q]
  exit: 2
  stderr: [schedule.csv, ':5:', field 'on', s_2^0 does not offer, 'it offers sbo, off']
- name: prism-adversary-bad-header
  parser: adversary
  file: adv.tra
  stderr: [adv.tra, ':1:', field 'header', expected 'states transitions']
- name: prism-adversary-bad-probability
  parser: adversary
  file: adv.tra
  stderr: [adv.tra, ':2:', field 'probability', 'expected a finite weight >= 0']
- name: prism-adversary-short-row
  parser: adversary
  file: adv.tra
  stderr: [adv.tra, ':2:', field 'transition', 'expected ''source target probability [action]''']
- name: prism-states-bad-header
  parser: states
  file: model.sta
  stderr: [model.sta, ':2:', field 'header', 'expected ''(variable,...)''']
- name: prism-states-bad-index
  parser: states
  file: model.sta
  stderr: [model.sta, ':3:', field 'state', expected a state index]
- name: prism-log-no-result
  parser: log_result
  file: out.log
  stderr: [out.log, field 'Result', 'no ''Result:'' line']
- name: prism-games-pareto-missing
  parser: games_pareto
  file: outg.log
  stderr: [outg.log, field 'Pareto set', 'no ''Resulting Pareto set:'' block']
- name: prism-games-pareto-malformed
  parser: games_pareto
  file: outg.log
  stderr: [outg.log, ':60:', field 'Pareto set', 'expected ''[''']
- name: yaml-window-zero
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.window, expected a positive integer]
- name: yaml-window-epsilon-without-auto
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':28:', abstraction.window_epsilon, 'window: auto']
- name: cli-window-not-a-window
  args: [run, '{case}/scenario.yaml', -o, '{out}', -q, --window, wide]
  exit: 2
  stderr: [field '--window', 'expected full, auto or an integer K', "got 'wide'"]
- name: cli-window-epsilon-without-auto
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q, --window, '4', --window-epsilon, '0.01']
  exit: 2
  stderr: [field '--window-epsilon', is used only with an automatic window]
- name: mdp-json-into-unbuilt-state
  args: [pareto, '{case}/mdp.json', -o, '{out}', -q]
  exit: 2
  stderr: [mdp.json, 'states[1].choices[1].transitions[0]', which is not built (beyond the window)]
- name: sweep-not-a-field
  args: [sweep, '{case}/sweep.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [sweep.yaml, ':4:', field 'localization_module.on_powr_w', 'designs d1, d2, d3, d4:', unknown key]
- name: sweep-rejected-value
  args: [sweep, '{case}/sweep.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [sweep.yaml, ':4:', field 'power.base_w', 'designs d2, d4']
- name: sweep-unknown-key
  args: [sweep, '{case}/sweep.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [sweep.yaml, ':4:', field 'requirments', unknown key]
- name: sweep-missing-base
  args: [sweep, '{case}/sweep.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [sweep.yaml, ':1:', field 'base', no-such-scenario.yaml, is not a file]
- name: yaml-sensor-measures-unknown
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, ':8:', 'sensors.odometry.measures[1]', "unknown state component 'heading'", 'x1, x2, v, theta']
- name: yaml-localization-measures-no-position
  args: [abstract, '{case}/scenario.yaml', -o, '{out}', -q]
  exit: 2
  stderr: [scenario.yaml, sensors.localization.measures, waypoint 1, 'expected x1, x2 added to sensors.localization.measures']
