#include "solver/random_mdp.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace tradeoff {
namespace {

// Uniform double in [a, b) from the standard engine's bits (the engine's output sequence is
// fixed by the standard, unlike std::uniform_real_distribution's).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()(double a = 0.0, double b = 1.0) {
    return a + (b - a) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int integer(int lo, int hi) { return lo + static_cast<int>((*this)() * (hi - lo + 1)); }

 private:
  std::mt19937_64 engine_;
};

// Two-way split of N particles: k collide, the rest reach `next`.
Choice two_way(Action a, StateId next, StateId coll, double p_coll, std::uint64_t n_particles,
               double energy_j, double energy_loc_j, double duration_s) {
  auto k = static_cast<std::uint64_t>(std::llround(std::clamp(p_coll, 0.0, 1.0) * n_particles));
  Choice c{a, {}, energy_j, energy_loc_j, duration_s};
  const double inv = 1.0 / static_cast<double>(n_particles);
  if (n_particles - k > 0) c.transitions.push_back({next, n_particles - k, (n_particles - k) * inv});
  if (k > 0) c.transitions.push_back({coll, k, k * inv});
  std::sort(c.transitions.begin(), c.transitions.end(),
            [](const Transition& x, const Transition& y) { return x.target < y.target; });
  return c;
}

// The last decision point's `end`: targ with the fraction p_targ of the particles, else free.
Choice end_choice(const TriangularMdp& mdp, double p_targ, std::uint64_t big_n) {
  const auto k = static_cast<std::uint64_t>(std::llround(p_targ * big_n));
  Choice c{Action::end, {}, 0.0, 0.0, 0.0};
  if (k > 0) c.transitions.push_back({mdp.targ(), k, k / static_cast<double>(big_n)});
  if (k < big_n) c.transitions.push_back({mdp.free(), big_n - k, (big_n - k) / static_cast<double>(big_n)});
  return c;
}

// random_triangular_mdp with two or more modules: the same draws per law, then for every module
// its own on-law risk and duration, and its own boot.
TriangularMdp random_modular_mdp(const RandomTriangularOptions& o) {
  const int n = o.waypoints;
  const std::uint64_t big_n = o.particles;
  std::vector<std::string> names;
  for (const RandomModule& rm : o.modules) names.push_back(rm.name);
  TriangularMdp mdp(n, big_n, names);
  const int modules = mdp.modules();
  Uniform u(o.seed);
  std::vector<double> dt(n + 1), dt_on(n + 1), risk(n + 1);
  for (int k = 1; k <= n; ++k) {
    dt[k] = u(2.0, 6.0);
    dt_on[k] = dt[k] * u(2.0, 5.0);
    risk[k] = u(0.0, 0.003);
  }
  // The final states' draws in the one-module MDP's order (j = 0..n), shared by every module, so
  // that two copies of one module give the one-module MDP's front.
  std::vector<double> targ_draw(static_cast<std::size_t>(n + 1));
  for (double& d : targ_draw) d = u(0.97, 1.0);
  const StateId coll = mdp.coll();
  auto off_risk = [&](int k, int since) {
    const double g = 1.0 + 0.35 * since;
    return std::min(0.9, risk[k] * g * g);
  };
  auto on_choice = [&](int k, int module) {
    const RandomModule& rm = o.modules[static_cast<std::size_t>(module)];
    const double d = dt_on[k] * rm.on_time_factor;
    Choice c = two_way(Action::on, mdp.decision_state(k, k, module), coll, rm.risk_factor * risk[k], big_n,
                       (o.base_power_w + rm.on_power_w) * d, rm.on_power_w * d, d);
    c.module = module;
    return c;
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : modules); ++m) {
        MdpState& s = mdp.state(mdp.decision_state(i, j, m));
        s.reached = big_n;
        if (i == n) {
          s.choices.push_back(end_choice(
              mdp, std::clamp((1.0 - 0.015 * (n - j)) * targ_draw[static_cast<std::size_t>(j)], 0.0, 1.0), big_n));
          continue;
        }
        const int k = i + 1;
        if (j == i) {
          if (i == 0)
            for (int mm = 0; mm < modules; ++mm) s.choices.push_back(on_choice(k, mm));
          else
            s.choices.push_back(on_choice(k, m));
        }
        s.choices.push_back(two_way(Action::off, mdp.decision_state(k, j, m), coll, off_risk(k, k - j), big_n,
                                    o.base_power_w * dt[k], 0.0, dt[k]));
        for (int mm = 0; mm < modules && j < i; ++mm) {
          const RandomModule& rm = o.modules[static_cast<std::size_t>(mm)];
          double t = 0.0, survive = 1.0;
          int to = i;
          while (to < n && t <= rm.boot_time_s) {
            ++to;
            t += dt[to];
            survive *= 1.0 - off_risk(to, to - j);
          }
          if (t <= rm.boot_time_s) continue;
          // As in the one-module MDP (which it equals for two copies of one module).
          const double on_s = dt_on[to] * rm.on_time_factor - dt[to] * 0.5;
          const double duration = t + on_s;
          Choice c = two_way(Action::sbo, mdp.decision_state(to, to, mm), coll, 1.0 - survive, big_n,
                             o.base_power_w * duration + rm.boot_energy_j + rm.on_power_w * (duration - rm.boot_time_s),
                             rm.boot_energy_j + rm.on_power_w * (duration - rm.boot_time_s), duration);
          c.module = mm;
          s.choices.push_back(std::move(c));
        }
      }
  mdp.provenance().scenario_name = "random-modular";
  mdp.provenance().seed = o.seed;
  return mdp;
}

}  // namespace

TriangularMdp random_triangular_mdp(const RandomTriangularOptions& o) {
  if (o.modules.size() >= 2) return random_modular_mdp(o);
  const int n = o.waypoints;
  const std::uint64_t big_n = o.particles;
  TriangularMdp mdp(n, big_n);
  Uniform u(o.seed);
  // Per law k = 1..n: nominal duration, the longer on-law duration, and base collision risk.
  std::vector<double> dt(n + 1), dt_on(n + 1), risk(n + 1);
  for (int k = 1; k <= n; ++k) {
    dt[k] = u(2.0, 6.0);
    dt_on[k] = dt[k] * u(2.0, 5.0);
    risk[k] = u(0.0, 0.003);
  }
  const StateId coll = mdp.coll();
  auto off_risk = [&](int k, int since) {  // law k, `since` laws without localization
    const double g = 1.0 + 0.35 * since;
    return std::min(0.9, risk[k] * g * g);
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j) {
      MdpState& s = mdp.state(mdp.decision_state(i, j));
      s.reached = big_n;
      if (i == n) {
        s.choices.push_back(end_choice(mdp, std::clamp((1.0 - 0.015 * (n - j)) * u(0.97, 1.0), 0.0, 1.0), big_n));
        continue;
      }
      const int k = i + 1;
      if (j == i) {
        s.choices.push_back(two_way(Action::on, mdp.decision_state(k, k), coll, 0.3 * risk[k], big_n,
                                    (o.base_power_w + o.on_power_w) * dt_on[k], o.on_power_w * dt_on[k],
                                    dt_on[k]));
      }
      s.choices.push_back(two_way(Action::off, mdp.decision_state(k, j), coll, off_risk(k, k - j), big_n,
                                  o.base_power_w * dt[k], 0.0, dt[k]));
      if (j < i) {
        // sbo: odometry through the boot, then law m with localization on.
        double t = 0.0, survive = 1.0;
        int m = i;
        while (m < n && t <= o.boot_time_s) {
          ++m;
          t += dt[m];
          survive *= 1.0 - off_risk(m, m - j);
        }
        if (t > o.boot_time_s) {
          const double on_s = dt_on[m] - dt[m] * 0.5;
          const double duration = t + on_s;
          s.choices.push_back(two_way(Action::sbo, mdp.decision_state(m, m), coll, 1.0 - survive, big_n,
                                      o.base_power_w * duration + o.boot_energy_j + o.on_power_w * (duration - o.boot_time_s),
                                      o.boot_energy_j + o.on_power_w * (duration - o.boot_time_s), duration));
        }
      }
    }
  mdp.provenance().scenario_name = "random-triangular";
  mdp.provenance().seed = o.seed;
  return mdp;
}

TriangularMdp random_acyclic_mdp(const RandomAcyclicOptions& o) {
  if (o.decision_states < 1 || o.max_choices < 1 || o.max_successors < 1)
    throw std::invalid_argument("random_acyclic_mdp: sizes must be positive");
  const int d = o.decision_states;
  Uniform u(o.seed);
  std::vector<MdpState> states(d + 3);
  const auto coll = static_cast<StateId>(d), targ = coll + 1, free = coll + 2;
  const Action names[] = {Action::on, Action::off, Action::sbo, Action::end};
  for (int s = 0; s < d; ++s) {
    states[s].kind = StateKind::decision;
    states[s].i = s;
    states[s].j = 0;
    states[s].reached = 1;
    const int choices = u.integer(1, o.max_choices);
    for (int c = 0; c < choices; ++c) {
      Choice ch{names[c % 4], {}, u(0.0, 10.0), u(0.0, 3.0), u(0.0, 5.0)};
      const int succ = u.integer(1, o.max_successors);
      std::vector<StateId> targets;
      for (int t = 0; t < succ; ++t) {
        // Later decision states or one of the three sinks.
        const int later = d - 1 - s;
        const int pick = u.integer(0, later + 2);
        const StateId target = pick < later ? static_cast<StateId>(s + 1 + pick)
                                            : static_cast<StateId>(coll + (pick - later));
        if (std::find(targets.begin(), targets.end(), target) == targets.end()) targets.push_back(target);
      }
      std::sort(targets.begin(), targets.end());
      std::vector<double> w;
      double total = 0.0;
      for (std::size_t t = 0; t < targets.size(); ++t) {
        w.push_back(u(0.05, 1.0));
        total += w.back();
      }
      double assigned = 0.0;
      for (std::size_t t = 0; t < targets.size(); ++t) {
        const double p = t + 1 == targets.size() ? 1.0 - assigned : w[t] / total;
        assigned += p;
        ch.transitions.push_back({targets[t], 0, p});
      }
      states[s].choices.push_back(std::move(ch));
    }
  }
  const StateKind kinds[] = {StateKind::coll, StateKind::targ, StateKind::free};
  for (int k = 0; k < 3; ++k) {
    MdpState& st = states[d + k];
    st.kind = kinds[k];
    st.i = st.j = -1;
    st.choices.push_back(Choice{Action::stay, {{static_cast<StateId>(d + k), 0, 1.0}}, 0.0, 0.0, 0.0});
  }
  (void)targ;
  (void)free;
  return TriangularMdp::general(std::move(states), 0);
}

RandomTriangularOptions two_module_options(int waypoints, std::uint64_t seed, std::uint64_t particles) {
  RandomTriangularOptions o;
  o.waypoints = waypoints;
  o.particles = particles;
  o.seed = seed;
  RandomModule gnss;
  gnss.name = "gnss";
  gnss.boot_time_s = 2.0;
  gnss.boot_energy_j = 10.0;
  gnss.on_power_w = 2.0;
  gnss.risk_factor = 0.8;
  gnss.on_time_factor = 0.6;
  RandomModule lidar;
  lidar.name = "lidar";
  lidar.boot_time_s = 7.0;
  lidar.boot_energy_j = 60.0;
  lidar.on_power_w = 12.0;
  lidar.risk_factor = 0.1;
  o.modules = {gnss, lidar};
  return o;
}

}  // namespace tradeoff
