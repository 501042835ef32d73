#include "abstraction/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "abstraction/collision_map.h"
#include "abstraction/geometry.h"
#include "abstraction/measurement_model.h"
#include "abstraction/simulation_setup.h"
#include "abstraction/triangular_mdp.h"
#include "common/input_error.h"
#include "common/one_line_text.h"

namespace tradeoff {

std::vector<std::string> Scenario::mdp_module_names() const {
  std::vector<std::string> names;
  if (modules.size() >= 2)
    for (const LocalizationModule& m : modules) names.push_back(m.name);
  return names;
}

const char* robot_model_name(RobotModel m) {
  switch (m) {
    case RobotModel::unicycle: return "unicycle";
    case RobotModel::linear2d: return "linear2d";
    case RobotModel::rover: return "rover";
  }
  return "?";
}

const char* belief_model_name(BeliefModel m) {
  switch (m) {
    case BeliefModel::nominal: return "nominal";
    case BeliefModel::on_chain: return "on-chain";
  }
  return "?";
}

std::string window_text(const AbstractionWindow& w) {
  switch (w.mode) {
    case AbstractionWindow::Mode::full: return "full";
    case AbstractionWindow::Mode::offset: return std::to_string(w.max_offset);
    case AbstractionWindow::Mode::automatic: return "auto";
  }
  return "?";
}

const char* covariance_model_name(CovarianceModel m) {
  switch (m) {
    case CovarianceModel::per_particle: return "per-particle";
    case CovarianceModel::shared: return "shared";
  }
  return "?";
}

namespace {

// FNV-1a over the file's bytes: a stable fingerprint for provenance, not a security hash.
std::string fingerprint(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

class Loader {
 public:
  explicit Loader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& problem) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw InputError(source_, line, field, problem);
  }

  // Rejects keys not in `allowed` (typos must not be silently ignored).
  void check_keys(const YAML::Node& map, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping (key: value lines)");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, join(path, key), "unknown key; expected one of: " + list);
      }
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  YAML::Node required(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node v = map[key];
    if (!v.IsDefined() || v.IsNull()) fail(map, join(path, key), "missing (required)");
    return v;
  }

  double number(const YAML::Node& v, const std::string& field) const {
    if (!v.IsScalar()) fail(v, field, "expected a number");
    const std::string text = v.Scalar();
    double d;
    try {
      std::size_t used = 0;
      d = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument("trailing");
    } catch (...) {
      // YAML's own spellings of infinity and NaN are read so that they can be refused clearly.
      if (text == ".inf" || text == ".Inf" || text == "-.inf" || text == ".nan" || text == ".NaN")
        fail(v, field, "expected a finite number, got " + text);
      fail(v, field, "expected a number, got '" + text + "'");
    }
    if (!std::isfinite(d)) fail(v, field, "expected a finite number, got " + text);
    return d;
  }
  double number_or(const YAML::Node& map, const std::string& path, const char* key, double dflt) const {
    const YAML::Node v = map[key];
    return v.IsDefined() && !v.IsNull() ? number(v, join(path, key)) : dflt;
  }
  double positive(const YAML::Node& v, const std::string& field) const {
    const double d = number(v, field);
    if (!(d > 0)) fail(v, field, "expected a positive number, got " + v.Scalar());
    return d;
  }
  double positive_or(const YAML::Node& map, const std::string& path, const char* key, double dflt) const {
    const YAML::Node v = map[key];
    return v.IsDefined() && !v.IsNull() ? positive(v, join(path, key)) : dflt;
  }
  double non_negative_or(const YAML::Node& map, const std::string& path, const char* key, double dflt) const {
    const YAML::Node v = map[key];
    if (!v.IsDefined() || v.IsNull()) return dflt;
    const double d = number(v, join(path, key));
    if (d < 0) fail(v, join(path, key), "expected a number >= 0, got " + v.Scalar());
    return d;
  }
  std::uint64_t count(const YAML::Node& v, const std::string& field, std::uint64_t max) const {
    if (!v.IsScalar()) fail(v, field, "expected a positive integer");
    const std::string text = v.Scalar();
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
      fail(v, field, "expected a positive integer, got '" + text + "'");
    if (text.size() > 19) fail(v, field, "expected at most " + std::to_string(max) + ", got " + text);
    const std::uint64_t n = std::stoull(text);
    if (n == 0) fail(v, field, "expected a positive integer, got 0");
    if (n > max) fail(v, field, "expected at most " + std::to_string(max) + ", got " + text);
    return n;
  }
  std::string string(const YAML::Node& v, const std::string& field) const {
    if (!v.IsScalar()) fail(v, field, "expected a string");
    return v.Scalar();
  }
  // A name that reaches the comments of generated files: one line of printable text.
  std::string name(const YAML::Node& v, const std::string& field) const {
    const std::string text = string(v, field);
    if (find_control_character(text) != std::string::npos)
      fail(v, field, "a control character (newline, tab, ...) in '" + one_line_text(text) +
                         "'; expected a name on one line of printable characters");
    if (text.size() > 200) fail(v, field, "expected a name of at most 200 characters");
    return text;
  }

  Point2 point(const YAML::Node& v, const std::string& field) const {
    if (!v.IsSequence() || v.size() != 2) fail(v, field, "expected a point [x_m, y_m]");
    return Point2{number(v[0], field + "[0]"), number(v[1], field + "[1]")};
  }

  Polygon polygon(const YAML::Node& v, const std::string& field) const {
    if (!v.IsSequence()) fail(v, field, "expected a polygon: a list of at least 3 points [x_m, y_m]");
    if (v.size() > kMaxPolygonVertices)
      fail(v, field, "a polygon of " + std::to_string(v.size()) + " vertices; expected at most " +
                         std::to_string(kMaxPolygonVertices));
    Polygon poly;
    for (std::size_t k = 0; k < v.size(); ++k)
      poly.push_back(point(v[k], field + "[" + std::to_string(k) + "]"));
    if (poly.size() < 3)
      fail(v, field, "expected a polygon with at least 3 vertices, got " + std::to_string(poly.size()));
    if (is_self_intersecting(poly)) fail(v, field, "self-intersecting polygon; expected a simple polygon");
    if (std::abs(doubled_area(poly)) < 1e-12) fail(v, field, "degenerate polygon (zero area)");
    return poly;
  }

  // boot_time_s, boot_energy_j and on_power_w of a module at `path`, all required.
  void module_costs(const YAML::Node& node, const std::string& path, LocalizationModule& mod) const {
    if (!node.IsMap()) fail(node, path, "expected a mapping (key: value lines)");
    if (path == "localization_module") check_keys(node, path, {"boot_time_s", "boot_energy_j", "on_power_w"});
    mod.boot_time_s = positive(required(node, path, "boot_time_s"), path + ".boot_time_s");
    mod.boot_energy_j = non_negative_or(node, path, "boot_energy_j", 0.0);
    if (!node["boot_energy_j"].IsDefined()) fail(node, path + ".boot_energy_j", "missing (required)");
    mod.on_power_w = non_negative_or(node, path, "on_power_w", 0.0);
    if (!node["on_power_w"].IsDefined()) fail(node, path + ".on_power_w", "missing (required)");
    // Bounds that keep every cost far below the MDP's reward limit (10^12).
    if (mod.on_power_w > 1e5) fail(node["on_power_w"], path + ".on_power_w", "expected at most 10^5 W");
    if (mod.boot_energy_j > 1e8) fail(node["boot_energy_j"], path + ".boot_energy_j", "expected at most 10^8 J");
  }

  // The sensors of one module as one measurement (fuse_measurement_models: they measure at
  // the same steps, and the information of two measurements of one component adds up), written
  // back as a Sensor: every component one std is the plain form, which keeps the kernel's path.
  // `node`: the module's list of sensors, whose line a refusal carries.
  Sensor fused_sensor(const std::vector<Sensor>& parts, const std::vector<std::string>& fields, RobotModel model,
                      double dt_s, const YAML::Node& node) const {
    if (parts.size() == 1) return parts.front();
    std::vector<MeasurementModel> models;
    for (const Sensor& p : parts) models.push_back(measurement_model(p, model, period_steps(p.rate_hz, dt_s)));
    MeasurementModel m;
    try {
      m = fuse_measurement_models(models, fields, source_);
    } catch (const InputError& e) {
      fail(node, e.field(), e.problem());
    }
    Sensor fused;
    fused.rate_hz = parts.front().rate_hz;
    for (int k = 0; k < m.dim; ++k)
      if (m.measures(k)) {
        fused.measures.push_back(k);
        fused.component_sigma.push_back(m.sigma[static_cast<std::size_t>(k)]);
      }
    fused.sigma = fused.component_sigma.front();
    if (m.is_full_uniform()) {
      fused.measures.clear();
      fused.component_sigma.clear();
    }
    return fused;
  }

  // One sensor mapping {sigma, rate_hz, measures} of a `model` robot (docs/scenario-format.md).
  Sensor sensor(const YAML::Node& v, const std::string& path, RobotModel model) const {
    check_keys(v, path, {"sigma", "rate_hz", "measures"});
    const std::vector<std::string>& names = state_component_names(model);
    const std::string expected_names = component_list_text(model) + " (model " + robot_model_name(model) + ")";
    Sensor s;
    if (const YAML::Node m = v["measures"]; m.IsDefined()) {
      if (!m.IsSequence() || m.size() == 0)
        fail(m, path + ".measures", "expected a non-empty list of state components from " + expected_names);
      for (std::size_t e = 0; e < m.size(); ++e) {
        const std::string field = path + ".measures[" + std::to_string(e) + "]";
        const std::string text = m[e].IsScalar() ? m[e].Scalar() : std::string();
        const auto it = std::find(names.begin(), names.end(), text);
        if (it == names.end())
          fail(m[e], field, "unknown state component '" + one_line_text(text) + "'; expected one of " + expected_names);
        const int k = static_cast<int>(it - names.begin());
        if (std::find(s.measures.begin(), s.measures.end(), k) != s.measures.end())
          fail(m[e], field, text + " is listed twice; expected each of " + expected_names + " at most once");
        s.measures.push_back(k);
      }
    }
    const YAML::Node sigma = required(v, path, "sigma");
    if (sigma.IsSequence()) {
      // A list gives one std per measured component, in the order of `measures` (all
      // components in the model's order when `measures` is left out).
      if (s.measures.empty())
        for (int k = 0; k < static_cast<int>(names.size()); ++k) s.measures.push_back(k);
      std::string listed;
      for (int k : s.measures) listed += (listed.empty() ? "" : ", ") + names[static_cast<std::size_t>(k)];
      if (sigma.size() != s.measures.size())
        fail(sigma, path + ".sigma",
             "a list of " + std::to_string(sigma.size()) + " values for the " + std::to_string(s.measures.size()) +
                 " measured components [" + listed + "]; expected one positive number per entry of " +
                 (v["measures"].IsDefined() ? path + ".measures" : "the model's components " + expected_names) +
                 ", or one number for all");
      for (std::size_t e = 0; e < sigma.size(); ++e)
        s.component_sigma.push_back(positive(sigma[e], path + ".sigma[" + std::to_string(e) + "]"));
      s.sigma = s.component_sigma.front();
    } else {
      s.sigma = positive(sigma, path + ".sigma");
    }
    s.rate_hz = positive(required(v, path, "rate_hz"), path + ".rate_hz");
    return s;
  }

  Scenario load(const YAML::Node& root) const;

 private:
  std::string source_;
};

Scenario Loader::load(const YAML::Node& root) const {
  if (!root.IsMap()) fail(root, "", "expected a scenario: a YAML mapping at the top level");
  check_keys(root, "", {"name", "model", "dt_s", "process_noise", "sensors", "controller", "rover",
                        "workspace", "trajectory", "localization_module", "localization_modules", "power", "abstraction",
                        "objectives"});
  Scenario sc;
  sc.name = root["name"].IsDefined() ? name(root["name"], "name")
                                     : std::filesystem::path(source_).stem().string();

  const YAML::Node model = required(root, "", "model");
  const std::string m = string(model, "model");
  if (m == "unicycle") sc.model = RobotModel::unicycle;
  else if (m == "linear2d") sc.model = RobotModel::linear2d;
  else if (m == "rover") sc.model = RobotModel::rover;
  else fail(model, "model", "expected one of unicycle, linear2d, rover; got '" + m + "'");

  const YAML::Node dt = required(root, "", "dt_s");
  sc.dt_s = positive(dt, "dt_s");

  const YAML::Node pn = required(root, "", "process_noise");
  check_keys(pn, "process_noise", {"sigma_w"});
  sc.sigma_w = positive(required(pn, "process_noise", "sigma_w"), "process_noise.sigma_w");

  // One module (`localization_module`) uses the sensor `localization`; a list of modules
  // (`localization_modules`) names its sensors, which may then be called anything.
  const YAML::Node sensors = required(root, "", "sensors");
  const bool module_list = root["localization_modules"].IsDefined();
  if (!module_list) check_keys(sensors, "sensors", {"odometry", "localization"});
  if (!sensors.IsMap()) fail(sensors, "sensors", "expected a mapping of named sensors (odometry: ..., ...)");
  std::vector<std::pair<std::string, Sensor>> named_sensors;
  std::vector<YAML::Node> sensor_nodes;
  for (const auto& kv : sensors) {
    const std::string key = kv.first.as<std::string>();
    if (!is_module_name(key))
      fail(kv.first, "sensors." + key, "expected a sensor name: a letter, then letters, digits or _");
    named_sensors.emplace_back(key, sensor(kv.second, "sensors." + key, sc.model));
    sensor_nodes.push_back(kv.first);
  }
  required(sensors, "sensors", "odometry");
  if (!module_list) required(sensors, "sensors", "localization");
  for (const auto& [key, s] : named_sensors) {
    if (key == "odometry") sc.odometry = s;
    if (!(sc.dt_s < 1.0 / s.rate_hz))
      fail(dt, "dt_s", "expected an integration step smaller than the " + key + " sensor period (1/" +
                           std::to_string(s.rate_hz) + " s)");
  }

  if (const YAML::Node c = root["controller"]; c.IsDefined()) {
    check_keys(c, "controller", {"gains", "v_min_mps", "lqr", "eps_mean_m", "eps_var", "timeout_s", "reach_radius_m"});
    ControllerParams& cp = sc.controller;
    if (const YAML::Node g = c["gains"]; g.IsDefined()) {
      check_keys(g, "controller.gains", {"k1", "k2", "k3", "k4"});
      cp.k1 = positive_or(g, "controller.gains", "k1", cp.k1);
      cp.k2 = positive_or(g, "controller.gains", "k2", cp.k2);
      cp.k3 = positive_or(g, "controller.gains", "k3", cp.k3);
      cp.k4 = positive_or(g, "controller.gains", "k4", cp.k4);
    }
    if (const YAML::Node l = c["lqr"]; l.IsDefined()) {
      check_keys(l, "controller.lqr", {"q", "r"});
      cp.lqr_q = positive_or(l, "controller.lqr", "q", cp.lqr_q);
      cp.lqr_r = positive_or(l, "controller.lqr", "r", cp.lqr_r);
    }
    cp.v_min_mps = positive_or(c, "controller", "v_min_mps", cp.v_min_mps);
    cp.eps_mean_m = positive_or(c, "controller", "eps_mean_m", cp.eps_mean_m);
    cp.eps_var = positive_or(c, "controller", "eps_var", cp.eps_var);
    cp.timeout_s = positive_or(c, "controller", "timeout_s", cp.timeout_s);
    cp.reach_radius_m = positive_or(c, "controller", "reach_radius_m", cp.reach_radius_m);
  }

  if (const YAML::Node r = root["rover"]; r.IsDefined()) {
    if (sc.model != RobotModel::rover) fail(r, "rover", "only allowed with model: rover");
    check_keys(r, "rover", {"max_speed_mps", "max_turn_rate_radps", "max_accel_mps2", "footprint_length_m", "footprint_width_m"});
    RoverLimits& rl = sc.rover;
    rl.max_speed_mps = positive_or(r, "rover", "max_speed_mps", rl.max_speed_mps);
    rl.max_turn_rate_radps = positive_or(r, "rover", "max_turn_rate_radps", rl.max_turn_rate_radps);
    rl.max_accel_mps2 = positive_or(r, "rover", "max_accel_mps2", rl.max_accel_mps2);
    rl.footprint_length_m = positive_or(r, "rover", "footprint_length_m", rl.footprint_length_m);
    rl.footprint_width_m = positive_or(r, "rover", "footprint_width_m", rl.footprint_width_m);
  }

  const YAML::Node ws = required(root, "", "workspace");
  check_keys(ws, "workspace", {"bounds", "obstacles", "target"});
  const YAML::Node bounds = required(ws, "workspace", "bounds");
  check_keys(bounds, "workspace.bounds", {"x_min_m", "x_max_m", "y_min_m", "y_max_m"});
  Workspace& w = sc.workspace;
  w.x_min_m = number(required(bounds, "workspace.bounds", "x_min_m"), "workspace.bounds.x_min_m");
  w.x_max_m = number(required(bounds, "workspace.bounds", "x_max_m"), "workspace.bounds.x_max_m");
  w.y_min_m = number(required(bounds, "workspace.bounds", "y_min_m"), "workspace.bounds.y_min_m");
  w.y_max_m = number(required(bounds, "workspace.bounds", "y_max_m"), "workspace.bounds.y_max_m");
  if (!(w.x_max_m > w.x_min_m)) fail(bounds, "workspace.bounds.x_max_m", "expected x_max_m > x_min_m");
  if (!(w.y_max_m > w.y_min_m)) fail(bounds, "workspace.bounds.y_max_m", "expected y_max_m > y_min_m");
  if ((w.x_max_m - w.x_min_m) * (w.y_max_m - w.y_min_m) > 1e6)
    fail(bounds, "workspace.bounds", "expected a workspace of at most 10^6 m^2");
  if (const YAML::Node obs = ws["obstacles"]; obs.IsDefined() && !obs.IsNull()) {
    if (!obs.IsSequence()) fail(obs, "workspace.obstacles", "expected a list of obstacles");
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const std::string path = "workspace.obstacles[" + std::to_string(k) + "]";
      check_keys(obs[k], path, {"name", "polygon"});
      w.obstacle_names.push_back(obs[k]["name"].IsDefined() ? name(obs[k]["name"], path + ".name")
                                                            : "obstacle-" + std::to_string(k + 1));
      w.obstacles.push_back(polygon(required(obs[k], path, "polygon"), path + ".polygon"));
    }
  }
  const YAML::Node target = required(ws, "workspace", "target");
  w.target = polygon(target, "workspace.target");
  std::size_t vertices = w.target.size();
  for (const Polygon& p : w.obstacles) vertices += p.size();
  if (vertices > kMaxWorkspaceVertices)
    fail(ws, "workspace", std::to_string(vertices) + " polygon vertices in all (obstacles and target); expected at most " +
                              std::to_string(kMaxWorkspaceVertices));

  const YAML::Node tr = required(root, "", "trajectory");
  check_keys(tr, "trajectory", {"initial_state", "waypoints"});
  const YAML::Node init = required(tr, "trajectory", "initial_state");
  const std::size_t dim = static_cast<std::size_t>(sc.state_dim());
  if (!init.IsSequence() || init.size() != dim)
    fail(init, "trajectory.initial_state",
         sc.model == RobotModel::linear2d ? "expected [x1_m, x2_m] for model linear2d"
                                          : "expected the full state [x1_m, x2_m, v_mps, theta_rad]");
  for (std::size_t k = 0; k < dim; ++k)
    sc.initial_state.push_back(number(init[k], "trajectory.initial_state[" + std::to_string(k) + "]"));
  const YAML::Node wps = required(tr, "trajectory", "waypoints");
  if (!wps.IsSequence() || wps.size() == 0)
    fail(wps, "trajectory.waypoints", "expected a non-empty list of waypoints [x_m, y_m]");
  if (wps.size() > 2000) fail(wps, "trajectory.waypoints", "expected at most 2000 waypoints");
  for (std::size_t k = 0; k < wps.size(); ++k)
    sc.waypoints.push_back(point(wps[k], "trajectory.waypoints[" + std::to_string(k) + "]"));

  if (module_list) {
    if (root["localization_module"].IsDefined())
      fail(root["localization_module"], "localization_module",
           "given together with localization_modules; expected one of them (one module, or a list of modules)");
    const YAML::Node list = root["localization_modules"];
    if (!list.IsSequence() || list.size() == 0 || list.size() > kMaxModules)
      fail(list, "localization_modules",
           "expected a list of 1 to " + std::to_string(kMaxModules) + " modules (- name: ..., sensors: [...], ...)");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "localization_modules[" + std::to_string(k) + "]";
      const YAML::Node node = list[k];
      check_keys(node, path, {"name", "sensors", "boot_time_s", "boot_energy_j", "on_power_w"});
      LocalizationModule mod;
      const YAML::Node name_node = required(node, path, "name");
      mod.name = string(name_node, path + ".name");
      if (!is_module_name(mod.name))
        fail(name_node, path + ".name",
             "expected a module name: a letter, then letters, digits or _ (actions are called on:NAME); got '" +
                 one_line_text(mod.name) + "'");
      for (const LocalizationModule& other : sc.modules)
        if (other.name == mod.name) fail(name_node, path + ".name", "the module name '" + mod.name + "' is used twice");
      mod.sensor_names.clear();
      const YAML::Node used = required(node, path, "sensors");
      if (!used.IsSequence() || used.size() == 0)
        fail(used, path + ".sensors", "expected a non-empty list of sensor names (keys of sensors:)");
      std::vector<Sensor> parts;
      for (std::size_t u = 0; u < used.size(); ++u) {
        const std::string field = path + ".sensors[" + std::to_string(u) + "]";
        const std::string sensor_name = string(used[u], field);
        auto it = std::find_if(named_sensors.begin(), named_sensors.end(),
                               [&](const auto& ns) { return ns.first == sensor_name; });
        if (it == named_sensors.end()) {
          std::string names;
          for (const auto& ns : named_sensors) names += (names.empty() ? "" : ", ") + ns.first;
          fail(used[u], field, "no sensor '" + one_line_text(sensor_name) + "'; expected one of: " + names);
        }
        if (std::find(mod.sensor_names.begin(), mod.sensor_names.end(), sensor_name) != mod.sensor_names.end())
          fail(used[u], field, "the sensor '" + sensor_name + "' is listed twice");
        mod.sensor_names.push_back(sensor_name);
        parts.push_back(it->second);
      }
      std::vector<std::string> fields;
      for (const std::string& name : mod.sensor_names) fields.push_back("sensors." + name);
      mod.sensor = fused_sensor(parts, fields, sc.model, sc.dt_s, used);
      module_costs(node, path, mod);
      sc.modules.push_back(std::move(mod));
    }
    // A sensor no module switches on (other than the odometry) is a mistake nobody would notice.
    for (std::size_t k = 0; k < named_sensors.size(); ++k) {
      const std::string& key = named_sensors[k].first;
      if (key == "odometry") continue;
      bool used = false;
      for (const LocalizationModule& mod : sc.modules)
        used = used || std::find(mod.sensor_names.begin(), mod.sensor_names.end(), key) != mod.sensor_names.end();
      if (!used)
        fail(sensor_nodes[k], "sensors." + key,
             "is used by no module; expected it in some localization_modules[k].sensors, or removed");
    }
  } else {
    const YAML::Node lm = required(root, "", "localization_module");
    if (lm.IsSequence())
      fail(lm, "localization_module",
           "expected a mapping (one module); several modules are a list under localization_modules");
    LocalizationModule mod;
    mod.sensor = named_sensors[static_cast<std::size_t>(
                                   std::find_if(named_sensors.begin(), named_sensors.end(),
                                                [](const auto& ns) { return ns.first == "localization"; }) -
                                   named_sensors.begin())]
                     .second;
    module_costs(lm, "localization_module", mod);
    sc.modules.push_back(std::move(mod));
  }

  const YAML::Node pw = required(root, "", "power");
  check_keys(pw, "power", {"base_w"});
  sc.base_power_w = non_negative_or(pw, "power", "base_w", 0.0);
  if (!pw["base_w"].IsDefined()) fail(pw, "power.base_w", "missing (required)");
  // Bounds that keep every cost far below the MDP's reward limit (10^12) and every law's step
  // count an int: a robot, not a power plant; a law of at most 10^6 integration steps.
  if (sc.base_power_w > 1e5) fail(pw["base_w"], "power.base_w", "expected at most 10^5 W");
  if (sc.controller.timeout_s / sc.dt_s > 1e6)
    fail(root["controller"]["timeout_s"], "controller.timeout_s",
         "expected at most 10^6 integration steps (controller.timeout_s / dt_s)");
  for (std::size_t k = 0; k < sc.modules.size(); ++k) {
    const std::string path = module_list ? "localization_modules[" + std::to_string(k) + "]" : "localization_module";
    const YAML::Node node = module_list ? root["localization_modules"][k] : root["localization_module"];
    if (sc.modules[k].boot_time_s / sc.dt_s > 1e6)
      fail(node["boot_time_s"], path + ".boot_time_s",
           "expected at most 10^6 integration steps (" + path + ".boot_time_s / dt_s)");
  }

  if (const YAML::Node ab = root["abstraction"]; ab.IsDefined()) {
    check_keys(ab, "abstraction", {"particles", "seed", "covariance", "belief", "window", "window_epsilon"});
    if (ab["particles"].IsDefined()) sc.particles = count(ab["particles"], "abstraction.particles", 0xffffffffull);
    if (ab["seed"].IsDefined()) {
      const YAML::Node s = ab["seed"];
      if (!s.IsScalar() || s.Scalar().empty() || s.Scalar().find_first_not_of("0123456789") != std::string::npos ||
          s.Scalar().size() > 19)
        fail(s, "abstraction.seed", "expected a non-negative integer below 10^19");
      sc.seed = std::stoull(s.Scalar());
    }
    if (ab["covariance"].IsDefined()) {
      const std::string c = string(ab["covariance"], "abstraction.covariance");
      if (c == "per-particle") sc.covariance = CovarianceModel::per_particle;
      else if (c == "shared") sc.covariance = CovarianceModel::shared;
      else fail(ab["covariance"], "abstraction.covariance", "expected per-particle or shared; got '" + c + "'");
    }
    if (ab["belief"].IsDefined()) {
      const std::string c = string(ab["belief"], "abstraction.belief");
      if (c == "nominal") sc.belief = BeliefModel::nominal;
      else if (c == "on-chain") sc.belief = BeliefModel::on_chain;
      else fail(ab["belief"], "abstraction.belief", "expected nominal or on-chain; got '" + c + "'");
    }
    if (ab["window"].IsDefined()) {
      const YAML::Node w = ab["window"];
      const std::string text = w.IsScalar() ? w.Scalar() : std::string();
      if (text == "full") {
        sc.window.mode = AbstractionWindow::Mode::full;
      } else if (text == "auto") {
        sc.window.mode = AbstractionWindow::Mode::automatic;
      } else {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          fail(w, "abstraction.window", "expected full, auto or a positive integer K (build s_i^j for i - j <= K); got '" +
                                            one_line_text(text) + "'");
        sc.window.mode = AbstractionWindow::Mode::offset;
        sc.window.max_offset = static_cast<int>(count(w, "abstraction.window", 100000));
      }
    }
    if (ab["window_epsilon"].IsDefined()) {
      const YAML::Node e = ab["window_epsilon"];
      if (sc.window.mode != AbstractionWindow::Mode::automatic)
        fail(e, "abstraction.window_epsilon", "is used only with window: auto; expected it removed or window: auto");
      sc.window.epsilon = number(e, "abstraction.window_epsilon");
      if (!(sc.window.epsilon > 0 && sc.window.epsilon < 1))
        fail(e, "abstraction.window_epsilon", "expected a number in (0, 1), got " + e.Scalar());
    }
  }

  if (const YAML::Node ob = root["objectives"]; ob.IsDefined()) {
    if (!ob.IsSequence()) fail(ob, "objectives", "expected a list such as [P_targ, P_coll, E_energy]");
    std::set<std::string> seen;
    for (std::size_t k = 0; k < ob.size(); ++k) {
      const std::string name = string(ob[k], "objectives[" + std::to_string(k) + "]");
      if (name != "P_targ" && name != "P_coll" && name != "E_energy" && name != "E_energy_loc" && name != "E_duration")
        fail(ob[k], "objectives[" + std::to_string(k) + "]",
             "expected one of P_targ, P_coll, E_energy, E_energy_loc, E_duration; got '" + name + "'");
      if (!seen.insert(name).second) fail(ob[k], "objectives[" + std::to_string(k) + "]", "duplicate objective " + name);
      sc.objectives.push_back(name);
    }
    if (sc.objectives.size() < 2 || sc.objectives.size() > 4)
      fail(ob, "objectives", "expected 2 to 4 objectives, got " + std::to_string(sc.objectives.size()));
  }

  // Geometry consistency: the trajectory must make sense in the workspace.
  const CollisionMap coll(sc.workspace, robot_radius_m(sc), 0.25);
  // What a colliding point meets: the first obstacle it is in (index, name, YAML line), else the
  // bounds. A scenario may have dozens of obstacles.
  const auto what_collides = [&](Point2 p) {
    const double radius = robot_radius_m(sc);
    std::ostringstream r;
    r << radius;
    const YAML::Node obs = ws["obstacles"];
    for (std::size_t k = 0; k < w.obstacles.size(); ++k)
      if (signed_distance(w.obstacles[k], p.x_m, p.y_m) - radius < 0)
        return "inside obstacle workspace.obstacles[" + std::to_string(k) + "]" +
               (obs[k]["name"].IsDefined() ? " '" + w.obstacle_names[k] + "'" : std::string()) + " (line " +
               std::to_string(obs[k].Mark().line + 1) + ")" +
               (radius > 0 ? ", inflated by the robot's radius " + r.str() + " m" : std::string());
    return std::string("outside the workspace bounds") +
           (radius > 0 ? " (by the robot's radius " + r.str() + " m)" : std::string());
  };
  const YAML::Node init_node = tr["initial_state"];
  if (coll.clearance(sc.initial_state[0], sc.initial_state[1]) < 0)
    fail(init_node, "trajectory.initial_state",
         "the initial position collides: " + what_collides({sc.initial_state[0], sc.initial_state[1]}));
  for (std::size_t k = 0; k < sc.waypoints.size(); ++k) {
    const Point2 p = sc.waypoints[k];
    if (coll.clearance(p.x_m, p.y_m) < 0)
      fail(wps[k], "trajectory.waypoints[" + std::to_string(k) + "]", "waypoint " + std::to_string(k + 1) + " collides: " + what_collides(p));
  }
  if (!point_in_polygon(w.target, sc.waypoints.back().x_m, sc.waypoints.back().y_m))
    fail(target, "workspace.target", "expected the target polygon to contain the last waypoint");
  return sc;
}

}  // namespace

Scenario load_scenario_tree(const YAML::Node& root, const std::string& source_name) {
  Loader loader(source_name);
  try {
    Scenario sc = loader.load(root);
    sc.source_path = source_name;
    return sc;
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
}

Scenario load_scenario_text(const std::string& text, const std::string& source_name) {
  // The same limit as for a file: text from elsewhere (a test, a fuzzer) takes no other path.
  if (text.size() > kMaxScenarioBytes)
    throw InputError(source_name, 0, "", "larger than " + std::to_string(kMaxScenarioBytes >> 20) +
                                             " MiB; expected a scenario YAML file of at most 1 MiB");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  Loader loader(source_name);
  Scenario sc;
  try {
    sc = loader.load(root);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
  sc.source_path = source_name;
  sc.source_hash = fingerprint(text);
  return sc;
}

std::string scenario_fingerprint(const std::string& bytes) { return fingerprint(bytes); }

Sensor load_sensor(const YAML::Node& node, const std::string& path, RobotModel model, const std::string& source_name) {
  try {
    return Loader(source_name).sensor(node, path, model);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, path, "unexpected YAML structure: " + e.msg);
  }
}

Scenario load_scenario(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError(path, 0, "", "not a regular file; expected a scenario YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the scenario file (does it exist?)");
  // Read at most one byte more than the limit, so that a file growing meanwhile is refused too.
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return load_scenario_text(text, path);  // refuses the one byte over the limit
}

}  // namespace tradeoff
