#include "sweep/design_adoption.h"

#include <cerrno>
#include <filesystem>
#include <map>
#include <set>

#include "common/input_error.h"
#include "sweep/design_result.h"

namespace tradeoff::sweep {

namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> adopt_finished_designs(const SweepPlan& plan, const std::string& out_dir) {
  const fs::path designs = fs::path(out_dir) / "designs";
  std::vector<std::pair<std::string, std::string>> moves;
  std::error_code ec;
  if (!fs::is_directory(designs, ec)) return moves;
  // Every finished directory by its key (the first in name order when two hold the same).
  std::map<std::string, std::string> by_key;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(designs, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.front() == '.' || !e.is_directory()) continue;
    names.insert(name);
  }
  for (const std::string& name : names)
    if (const auto r = read_design_result((designs / name).string())) by_key.emplace(r->key, name);
  // Directories that stay where they are: finished for the design that has their id now.
  std::set<std::string> kept;
  for (const Design& d : plan.designs)
    if (const auto r = read_design_result((designs / d.id).string()); r && r->key == d.key) kept.insert(d.id);
  std::vector<std::pair<std::string, std::string>> wanted;
  std::set<std::string> taken;
  for (const Design& d : plan.designs) {
    if (kept.count(d.id)) continue;
    const auto it = by_key.find(d.key);
    if (it == by_key.end() || kept.count(it->second) || taken.count(it->second)) continue;
    taken.insert(it->second);
    wanted.emplace_back(it->second, d.id);
  }
  if (wanted.empty()) return moves;
  // Two steps, so that a chain (d05 -> d06, d06 -> d07) never overwrites a source not yet moved.
  auto move = [](const fs::path& from, const fs::path& to) {
    std::error_code e;
    fs::rename(from, to, e);
    if (e) throw EnvironmentError(from.string(), "cannot move the finished design to " + to.string(), e.value());
  };
  std::vector<fs::path> parked;
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    parked.push_back(designs / (".adopted-" + std::to_string(k)));
    std::error_code e;
    fs::remove_all(parked.back(), e);
    move(designs / wanted[k].first, parked.back());
  }
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const fs::path target = designs / wanted[k].second;
    std::error_code e;
    fs::remove_all(target, e);
    if (e) throw EnvironmentError(target.string(), "cannot remove the stale design directory", e.value());
    move(parked[k], target);
    // The result names the id it is filed under; the scenario.yaml beside it stays as it ran.
    if (auto r = read_design_result(target.string())) {
      r->id = wanted[k].second;
      write_design_result(*r, target.string());
    }
    moves.push_back(wanted[k]);
  }
  return moves;
}

}  // namespace tradeoff::sweep
