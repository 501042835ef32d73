// `tradeoff sweep SWEEP.yaml -o OUT`: a design study. Plans every design of the sweep file (and
// checks each one's scenario) before anything runs, runs the designs not yet finished, locally
// as parallel processes or as one Slurm job array (--engine slurm), and writes the summaries
// OUT/sweep.{csv,json,md} and figures from the design directories OUT/designs/<id>/.
// `tradeoff sweep OUT --collect` rebuilds the summaries; `--design ID` runs one design (what
// the local processes and the Slurm tasks do). docs/sweep-format.md has the file and the outputs.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/command.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/atomic_file.h"
#include "common/file_bytes.h"
#include "common/input_error.h"
#include "common/one_line_text.h"
#include "common/progress.h"
#include "common/staged_directory.h"
#include "sweep/design_adoption.h"
#include "sweep/design_plan.h"
#include "sweep/design_result.h"
#include "sweep/local_engine.h"
#include "sweep/slurm_engine.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_figures.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_summary.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;
using namespace tradeoff::sweep;

std::string this_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw EnvironmentError("/proc/self/exe", "cannot find this program to start the designs", ec.value());
  return p.string();
}

int run_one_design(const std::string& out_dir, const std::string& id, bool by_index, unsigned threads, bool force,
                   bool quiet, double max_memory_mb) {
  const std::size_t memory_cap = memory_cap_bytes(max_memory_mb);
  const SweepPlan plan = read_plan(out_dir);
  const Design* d = nullptr;
  if (by_index) {
    char* end = nullptr;
    const unsigned long long k = std::strtoull(id.c_str(), &end, 10);
    if (id.empty() || *end != '\0' || k >= plan.designs.size())
      throw InputError("command line", 0, "--design-index",
                       fmt::format("expected a design index from 0 to {}", plan.designs.size() - 1));
    d = &plan.designs[k];
  } else {
    d = plan.find(id);
    if (!d) throw InputError("command line", 0, "--design", "no design " + id + " in " + out_dir + "/plan.json");
  }
  const fs::path dir(design_dir(out_dir, *d));
  if (!force && design_finished(out_dir, *d)) {
    if (!quiet) std::cout << "design " << d->id << ": already finished (its result matches the plan); --force runs it again\n";
    return kOk;
  }
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(dir);
  std::error_code ec;
  fs::remove(dir / kDesignResultFile, ec);  // from here until the new one exists, not finished
  std::vector<std::string> args = {planned_scenario_path(out_dir, *d), "-o", dir.string(), "--force",
                                   "-j", std::to_string(threads)};
  if (max_memory_mb > 0) {
    args.push_back("--max-memory");
    args.push_back(fmt::format("{}", max_memory_mb));
  }
  if (quiet) args.push_back("-q");
  for (const std::string& a : plan.run_arguments()) args.push_back(a);
  const auto& commands = command_registry();
  const auto run = std::find_if(commands.begin(), commands.end(), [](const Command& c) { return c.name == "run"; });
  const int rc = run->run(args);
  if (rc != kOk) return rc;
  DesignResult r = evaluate_design(dir.string(), *d, plan, memory_cap);
  r.wall_s = seconds_since(start);
  write_design_result(r, dir.string());
  if (!quiet) std::cout << "design " << d->id << ": finished in " << fmt::format("{:.1f}", r.wall_s) << " s\n";
  return kOk;
}

// Rebuilds the summary files and figures from the design directories, staged into OUT together.
int write_summaries(const SweepPlan& plan, StagedDirectory& staged, const std::string& out,
                    const std::map<std::string, TaskOutcome>& outcomes, bool figures, std::size_t memory_cap,
                    double sweep_wall_s, bool slurm_job_running = false) {
  const SweepSummary s = summarize_sweep(plan, collect_rows(plan, out, outcomes, memory_cap, slurm_job_running));
  const fs::path st(staged.path());
  {
    AtomicFile csv((st / "sweep.csv").string());
    write_sweep_csv(s, csv.stream());
    csv.commit();
    AtomicFile json((st / "sweep.json").string());
    write_sweep_json(s, json.stream());
    json.commit();
  }
  SweepFigures figs;
  if (figures) figs = make_sweep_figures(s, (st / "figures").string(), out, memory_cap);
  std::vector<std::string> svgs;
  for (const std::string& f : figs.files)
    if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") svgs.push_back(f);
  write_file_atomically((st / "sweep.md").string(), sweep_markdown(s, svgs));
  // Times differ from run to run and engine to engine, so they are kept apart from the summaries.
  std::string timing = "design,status,wall_s\n";
  double sum_s = 0;
  for (const SweepRow& row : s.rows) {
    timing += fmt::format("{},{},{}\n", row.design->id, design_status_name(row.status),
                          row.result ? fmt::format("{:.3f}", row.result->wall_s) : "");
    if (row.result) sum_s += row.result->wall_s;
  }
  write_file_atomically((st / "timing.csv").string(), timing);
  staged.commit();

  for (const std::string& n : figs.notes) std::cerr << "note: " << n << "\n";
  std::cout << fmt::format("sweep {}: {} of {} designs done, {} failed, {} not run", one_line_text(plan.name), s.done(),
                           s.rows.size(), s.failed(), s.rows.size() - s.done() - s.failed());
  if (sweep_wall_s > 0) std::cout << fmt::format(" ({:.1f} s; the designs' own times add up to {:.1f} s)", sweep_wall_s, sum_s);
  std::cout << "\n";
  if (!s.ranking.empty()) {
    const SweepRow& best = s.rows[s.ranking.front()];
    const std::string params = parameters_text(plan, *best.design);
    const ObjectiveValues& c = best.result->answers.cheapest;
    std::cout << fmt::format("best: {} ({}): min E_energy {:.1f} J at P_targ {:.4f}, P_coll {:.4f}; {} of {} designs meet {}\n",
                             best.design->id, one_line_text(params), c.energy_j, c.p_targ, c.p_coll, s.ranking.size(),
                             s.done(), plan.requirements_text.empty() ? "no requirement" : plan.requirements_text);
  } else if (s.done() > 0) {
    std::cout << "no finished design meets " << plan.requirements_text << "\n";
  }
  for (const SweepRow& row : s.rows)
    if (row.status == DesignStatus::failed)
      std::cout << fmt::format("failed: {}: {} (log: {})\n", row.design->id, one_line_text(row.failure),
                               (fs::path(out) / row.log).string());
  std::cout << "wrote " << (fs::path(out) / "sweep.md").string() << "\n";
  // A sweep is a success only when every planned design has its result.
  return s.done() < s.rows.size() ? kCheckFailed : kOk;
}

// A directory that holds something other than a sweep is not taken over.
void check_sweep_output(const std::string& out, bool force) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw InputError(out, 0, "--output", "exists and is not a directory");
  if (fs::exists(fs::path(out) / kPlanFile, ec) || force) return;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".partial-", 0) == 0) continue;
    throw InputError(out, 0, "--output",
                     "holds files but no sweep (no plan.json); give another directory, or --force to use it anyway");
  }
}

// True while the Slurm job recorded in OUT still has tasks queued or running; false also where
// Slurm cannot be asked (another machine): then the design directories are all there is.
bool recorded_slurm_job_running(const std::string& out, const SlurmOptions& slurm, SlurmSubmission& sub) {
  if (!read_submission(out, sub)) return false;
  try {
    return slurm_job_active(sub.job_ids(), slurm, out);
  } catch (const ExternalError&) {
    return false;
  }
}

int run_sweep(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string input, out_dir, engine = "local", design, design_index;
  unsigned cores = 0, threads_per_design = 0;
  bool force = false, dry_run = false, collect = false, no_wait = false, no_figures = false, quiet = false;
  double max_memory_mb = 0;
  SlurmOptions slurm;
  opts.add_options()
      ("input", po::value(&input)->required(), "the sweep file (SWEEP.yaml), or OUT with --collect / --design")
      ("output,o", po::value(&out_dir), "output directory OUT (with SWEEP.yaml)")
      ("engine", po::value(&engine)->default_value(engine), "local (processes on this machine) or slurm (one job array)")
      ("threads,j", po::value(&cores)->default_value(0),
       "local: cores to use in all (0 = every core); with --design: the design's threads")
      ("threads-per-design", po::value(&threads_per_design)->default_value(0),
       "threads of each design (0 = the sweep file's run.threads, default 1)")
      ("force", po::bool_switch(&force), "run every design again, finished or not")
      ("dry-run", po::bool_switch(&dry_run), "plan and check every design, print them, run and write nothing")
      ("collect", po::bool_switch(&collect), "OUT: rebuild the summaries from the design directories")
      ("no-wait", po::bool_switch(&no_wait), "slurm: submit and return; collect later with --collect")
      ("design", po::value(&design), "OUT: run this one planned design (by id)")
      ("design-index", po::value(&design_index), "OUT: run the planned design with this index (Slurm's array task)")
      ("sbatch", po::value(&slurm.sbatch)->default_value(slurm.sbatch), "slurm: the sbatch program (squeue is taken from beside it)")
      ("partition", po::value(&slurm.partition), "slurm: the partition")
      ("time", po::value(&slurm.time_limit), "slurm: time limit per design (sbatch --time, e.g. 30:00)")
      ("mem", po::value(&slurm.memory), "slurm: memory per design (sbatch --mem, e.g. 4G)")
      ("slurm-arg", po::value(&slurm.extra)->composing(), "slurm: a further sbatch option, e.g. --account=robots (repeatable)")
      ("poll", po::value(&slurm.poll_s)->default_value(slurm.poll_s), "slurm: seconds between squeue polls")
      ("array-size", po::value(&slurm.array_size)->default_value(slurm.array_size),
       "slurm: tasks per job array at most (below the cluster's MaxArraySize)")
      ("no-figures", po::bool_switch(&no_figures), "no gnuplot figures (the sweep's and each design's)")
      ("max-memory", po::value(&max_memory_mb)->default_value(0),
       "each design's memory cap in MiB, passed to its run (0 = half of physical memory)")
      ("quiet,q", po::bool_switch(&quiet), "only warnings, errors, the summary and what was written (docs/outputs.md)");
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  if (!parse_options("sweep", "SWEEP.yaml -o OUT [options] | OUT --collect | OUT --design ID", opts, pos, args, vm))
    return kOk;
  if (quiet) Progress::set_enabled(false);
  const std::size_t memory_cap = memory_cap_bytes(max_memory_mb);
  if (engine != "local" && engine != "slurm")
    throw InputError("command line", 0, "--engine", "expected local or slurm, got \"" + engine + "\"");
  if (!(slurm.poll_s > 0 && slurm.poll_s <= 3600)) throw InputError("command line", 0, "--poll", "expected 0 < seconds <= 3600");
  if (slurm.array_size < 1 || slurm.array_size > 1000000)
    throw InputError("command line", 0, "--array-size", "expected 1 to 1000000 tasks per array");
  if (!design.empty() || !design_index.empty()) {
    if (!design.empty() && !design_index.empty())
      throw InputError("command line", 0, "--design", "give --design or --design-index, not both");
    return run_one_design(input, design.empty() ? design_index : design, design.empty(), resolve_threads(cores ? cores : 1),
                          force, quiet, max_memory_mb);
  }
  if (collect) {
    if (!out_dir.empty()) throw InputError("command line", 0, "--collect", "takes OUT as its argument, not -o");
    const SweepPlan plan = read_plan(input);
    StagedDirectory staged(input);
    SlurmSubmission sub;
    const bool running = recorded_slurm_job_running(input, slurm, sub);
    if (running)
      std::cerr << "note: Slurm job " << sub.job_ids() << " still has tasks queued or running; collect again when it ends\n";
    return write_summaries(plan, staged, input, {}, !no_figures, memory_cap, 0.0, running);
  }
  if (out_dir.empty() && !dry_run) throw InputError("command line", 0, "--output", "required: where to write the sweep (-o OUT)");

  const auto start = std::chrono::steady_clock::now();
  if (threads_per_design > kMaxThreads)
    throw InputError("command line", 0, "--threads-per-design", fmt::format("expected at most {}", kMaxThreads));
  SweepSpec spec = load_sweep_spec(input);
  if (no_figures) spec.figures = false;  // before planning: whether a design has figures is part of its key
  SweepPlan plan = plan_sweep(spec);
  if (threads_per_design > 0) plan.threads_per_design = threads_per_design;
  const double t_plan = seconds_since(start);
  if (dry_run) {
    for (const Design& d : plan.designs) std::cout << d.id << "  " << one_line_text(parameters_text(plan, d)) << "\n";
    std::cout << fmt::format("sweep {}: {} designs planned and checked in {:.3f} s (dry run: nothing written)\n",
                             one_line_text(plan.name), plan.designs.size(), t_plan);
    return kOk;
  }
  // OUT/sweep.yaml is not in the list: it is the sweep file's own bytes (a resume from OUT's copy).
  OutputGuard guard;
  guard.reads(input, "the sweep file this command reads");
  guard.reads(spec.base_path, "the base scenario this command reads");
  guard.check_directory(out_dir, "-o",
                        {"plan.json", "designs/", "sweep.csv", "sweep.json", "sweep.md", "timing.csv", "figures/", "slurm/"});
  check_sweep_output(out_dir, force);
  StagedDirectory staged(out_dir);
  // The designs of a Slurm job still in the queue would be written twice.
  if (SlurmSubmission previous; recorded_slurm_job_running(out_dir, slurm, previous))
    throw OutputBusyError("Slurm job " + previous.job_ids() + " of this sweep still has tasks queued or running in " +
                          out_dir + "; wait for it (then `tradeoff sweep " + out_dir + " --collect`) or scancel it");
  write_plan(plan, out_dir);
  write_file_atomically((fs::path(out_dir) / "sweep.yaml").string(), read_file_bytes(input));

  if (!force) {
    const auto moves = adopt_finished_designs(plan, out_dir);
    if (!moves.empty()) {
      std::string list;
      for (std::size_t k = 0; k < moves.size() && k < 8; ++k)
        list += (k ? ", " : "") + moves[k].first + " -> " + moves[k].second;
      if (moves.size() > 8) list += fmt::format(" and {} more", moves.size() - 8);
      std::cout << fmt::format("kept {} finished design{} under {} new id{}: {}\n", moves.size(),
                               moves.size() == 1 ? "" : "s", moves.size() == 1 ? "its" : "their",
                               moves.size() == 1 ? "" : "s", list);
    }
  }
  std::vector<const Design*> to_run;
  for (const Design& d : plan.designs)
    if (force || !design_finished(out_dir, d)) to_run.push_back(&d);
  const std::size_t already = plan.designs.size() - to_run.size();
  const unsigned total_cores = resolve_threads(cores);
  // What the sweep will do (and what it resumes), a result also under --quiet.
  std::cout << fmt::format("sweep {}: {} designs planned and checked in {:.2f} s; {} to run, {} already finished\n",
                           one_line_text(plan.name), plan.designs.size(), t_plan, to_run.size(), already);
  std::map<std::string, TaskOutcome> outcomes;
  if (!to_run.empty() && engine == "local") {
    std::vector<DesignTask> tasks;
    for (const Design* d : to_run) tasks.push_back({d->id, d->cost});
    LocalEngineOptions lo;
    lo.tradeoff_exe = this_executable();
    lo.out_dir = fs::absolute(out_dir).string();
    lo.cores = total_cores;
    lo.threads_per_design = plan.threads_per_design;
    lo.force = force;
    lo.max_memory_mb = max_memory_mb;
    lo.designs_total = plan.designs.size();
    lo.designs_done = already;
    const unsigned at_once = std::max(
        1u, std::min<unsigned>(static_cast<unsigned>(to_run.size()), total_cores / std::max(1u, plan.threads_per_design)));
    if (!quiet)
      std::cout << fmt::format("local: {} design{} at a time, {} thread{} each\n", at_once, at_once == 1 ? "" : "s",
                               plan.threads_per_design, plan.threads_per_design == 1 ? "" : "s");
    std::cout.flush();
    for (TaskOutcome& o : run_designs_locally(tasks, lo)) outcomes[o.id] = std::move(o);
  } else if (!to_run.empty()) {
    std::vector<std::size_t> indices;
    for (const Design* d : to_run) indices.push_back(d->index);
    slurm.cpus_per_task = plan.threads_per_design;
    slurm.force = force;
    slurm.max_memory_mb = max_memory_mb;
    const SlurmSubmission sub = submit_design_arrays(plan.name, indices, this_executable(), out_dir, slurm);
    if (sub.arrays.size() == 1)
      std::cout << fmt::format("slurm: submitted job array {} ({} task{}, {} cpu{} each): {}\n", sub.job_ids(),
                               indices.size(), indices.size() == 1 ? "" : "s", slurm.cpus_per_task, slurm.cpus_per_task == 1 ? "" : "s",
                               sub.arrays[0].script);
    else
      std::cout << fmt::format("slurm: submitted job arrays {} ({} tasks in all, at most {} per array, {} cpu{} each)\n",
                               sub.job_ids(), indices.size(), slurm.array_size, slurm.cpus_per_task,
                               slurm.cpus_per_task == 1 ? "" : "s");
    std::cout.flush();
    if (no_wait) {
      staged.commit();
      std::cout << "collect the results when the job has ended: tradeoff sweep " << out_dir << " --collect\n";
      return kOk;
    }
    Progress progress(fmt::format("sweep (Slurm job {})", sub.job_ids()), plan.designs.size(), "designs");
    std::size_t shown = 0;
    progress.advance(already);
    shown = already;
    wait_for_slurm_job(sub.job_ids(), slurm, out_dir, [&] {
      std::size_t now = already;
      for (const Design* d : to_run) now += design_finished(out_dir, *d) ? 1 : 0;
      progress.advance(now > shown ? now - shown : 0);  // also redraws the clock between designs
      shown = std::max(shown, now);
    });
  }
  return write_summaries(plan, staged, out_dir, outcomes, !no_figures, memory_cap, seconds_since(start));
}

TRADEOFF_REGISTER_COMMAND("sweep", "a design study: many variants of a scenario, locally or on Slurm, one report", 75,
                          run_sweep);

}  // namespace
}  // namespace tradeoff::cli
