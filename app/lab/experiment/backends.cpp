// Where cells run: a local pool of worker processes or Slurm job arrays; and the cost model that
// orders them and estimates the time.
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lab/experiment/runner.h"
#include "engine/io/atomic_file.h"

extern char** environ;

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

// Work of a cell in units of one episode (learning or test), and CPU seconds per unit before any
// cell of the kind was measured (le-RLPR on the office, Release build, one core).
double workUnits(const Cell& c) {
  const TrainConfig& k = c.config;
  switch (c.kind) {
    case CellKind::kTrain: {
      const int evals = (k.eval.every > 0 ? k.episodes / k.eval.every : 0) + 2;
      return k.episodes + static_cast<double>(evals) * k.eval.starts;
    }
    case CellKind::kEval:
      return k.eval.starts;
    case CellKind::kAgreement:
    case CellKind::kCensus:
      return 1.0;
  }
  return 1.0;
}

double defaultFactor(const Cell& c) {
  if (c.kind == CellKind::kCensus || c.kind == CellKind::kAgreement) return 2.0;
  return c.config.repr == rl::ObserverKind::kMetric ? 2e-3 : 1e-3;
}

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

std::string factorKey(const Cell& c) {
  return std::string(kindName(c.kind)) + " " + c.config.map + " " + rl::observerName(c.config.repr);
}

std::string duration(double s) {
  char buf[64];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%.0f min %02.0f s", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(buf, sizeof buf, "%.0f h %02.0f min", std::floor(s / 3600),
                  std::floor(std::fmod(s, 3600) / 60));
  return buf;
}

// The cells that (transitively) read `key`.
std::set<std::string> dependents(const std::vector<const Cell*>& cells, const std::string& key) {
  std::set<std::string> out = {key};
  for (bool grew = true; grew;) {
    grew = false;
    for (const Cell* c : cells)
      if (!c->fromKey.empty() && out.count(c->fromKey) && out.insert(c->key).second) grew = true;
  }
  out.erase(key);
  return out;
}

// Single quotes for /bin/sh.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    const fs::path candidate = fs::path(p.substr(start, end - start)) / program;
    if (access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

// Runs a shell command; its standard output in `out`, false unless it exited with 0.
bool capture(const std::string& command, std::string& out) {
  out.clear();
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return false;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

void CostModel::calibrate(const std::string& dir, const CellIndex& index) {
  std::string error;
  calibrate(dir, index, {}, error);
}

bool CostModel::calibrate(const std::string& dir, const CellIndex& index,
                          const std::vector<std::string>& others, std::string& error) {
  std::vector<std::pair<std::string, CellIndex>> folders = {{dir, index}};
  for (const std::string& other : others) {
    CellIndex i;
    if (!loadCellIndex(other, i, error)) return false;
    folders.emplace_back(other, std::move(i));
  }
  std::map<std::string, std::pair<double, double>> sums;  // key -> (cpu, units)
  double measured = 0.0, predicted = 0.0;
  samples_ = 0;
  for (const auto& [folder, cells] : folders) {
    std::set<std::string> seen;
    for (const Cell& c : cells.cells) {
      if (!seen.insert(c.key).second) continue;
      std::string e;
      auto text = engine::readFile((fs::path(cellDir(folder, c.key)) / "timing.json").string(), e);
      if (!text) continue;
      auto j = nlohmann::json::parse(*text, nullptr, false);
      if (j.is_discarded() || !j.contains("cpu_seconds") || !j["cpu_seconds"].is_number()) continue;
      const double cpu = j["cpu_seconds"].get<double>();
      auto& s = sums[factorKey(c)];
      s.first += cpu;
      s.second += workUnits(c);
      measured += cpu;
      predicted += defaultFactor(c) * workUnits(c);
      ++samples_;
    }
  }
  factor_.clear();
  for (const auto& [key, s] : sums)
    if (s.second > 0) factor_[key] = s.first / s.second;
  scale_ = predicted > 0 && measured > 0 ? measured / predicted : 1.0;
  return true;
}

double CostModel::estimate(const Cell& c) const {
  auto it = factor_.find(factorKey(c));
  const double f = it != factor_.end() ? it->second : defaultFactor(c) * scale_;
  return f * workUnits(c);
}

std::vector<ScheduledExperiment> scheduleByExperiment(const std::vector<const Cell*>& cells,
                                                      const CellIndex& index,
                                                      const CostModel& model) {
  // Which experiments each key belongs to (a shared cell is listed once per experiment).
  std::map<std::string, std::set<std::string>> owners;
  for (const Cell& c : index.cells) owners[c.key].insert(c.experiment);
  std::map<std::string, double> work;
  for (const Cell* c : cells)
    for (const std::string& e : owners[c->key]) work[e] += model.estimate(*c);
  // Least work left first, ties in the order the experiments were given.
  std::vector<std::string> names;
  for (const ExperimentFile& f : index.experiments) names.push_back(f.name);
  for (const auto& [e, w] : work)
    if (std::find(names.begin(), names.end(), e) == names.end()) names.push_back(e);
  std::stable_sort(names.begin(), names.end(),
                   [&](const std::string& a, const std::string& b) { return work[a] < work[b]; });
  std::vector<ScheduledExperiment> out;
  std::set<std::string> taken;
  for (const std::string& e : names) {
    ScheduledExperiment s{e, {}};
    for (const Cell* c : cells)
      if (owners[c->key].count(e) && taken.insert(c->key).second) s.cells.push_back(c);
    std::stable_sort(s.cells.begin(), s.cells.end(), [&](const Cell* a, const Cell* b) {
      return model.estimate(*a) > model.estimate(*b);
    });
    if (!s.cells.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<const Cell*> scheduleOrder(const std::vector<const Cell*>& cells,
                                       const CellIndex& index, const CostModel& model) {
  std::vector<const Cell*> ordered;
  for (const ScheduledExperiment& s : scheduleByExperiment(cells, index, model))
    ordered.insert(ordered.end(), s.cells.begin(), s.cells.end());
  return ordered;
}

double estimateWall(const std::vector<const Cell*>& cells, const CostModel& model, int jobs) {
  std::set<std::string> pending, finished;
  for (const Cell* c : cells) pending.insert(c->key);
  std::vector<const Cell*> left = cells;
  std::vector<std::pair<double, std::string>> running;  // end time, key
  double now = 0.0;
  while (!left.empty() || !running.empty()) {
    // Start the first ready cells, in the order given, on the free workers.
    for (auto it = left.begin(); it != left.end() && static_cast<int>(running.size()) < jobs;) {
      const Cell* c = *it;
      const bool ready =
          c->fromKey.empty() || !pending.count(c->fromKey) || finished.count(c->fromKey);
      if (!ready) {
        ++it;
        continue;
      }
      running.push_back({now + model.estimate(*c), c->key});
      it = left.erase(it);
    }
    if (running.empty()) break;  // unreachable with a well-formed index
    auto first = std::min_element(running.begin(), running.end());
    now = first->first;
    finished.insert(first->second);
    running.erase(first);
  }
  return now;
}

namespace {

// The plan of a local run: cells, the estimated CPU and wall time, and with several experiments
// what each has left, in the order they are run.
void printPlan(const CellIndex& index, const CostModel& model,
               const std::vector<const Cell*>& pending, size_t total, size_t already, int jobs) {
  double cpu = 0.0;
  for (const Cell* c : pending) cpu += model.estimate(*c);
  std::printf(
      "%zu cells (%zu done, %zu to run): estimated %s CPU, %s wall with %d jobs%s\n", total,
      already, pending.size(), duration(cpu).c_str(),
      duration(estimateWall(pending, model, jobs)).c_str(), jobs,
      model.calibratedFrom() > 0
          ? (" (calibrated on " + std::to_string(model.calibratedFrom()) + " cells)").c_str()
          : " (uncalibrated)");
  if (index.experiments.size() > 1)
    for (const ScheduledExperiment& s : scheduleByExperiment(pending, index, model)) {
      double share = 0.0;
      for (const Cell* c : s.cells) share += model.estimate(*c);
      std::printf("  %s: %zu cells, %s CPU\n", s.name.c_str(), s.cells.size(),
                  duration(share).c_str());
    }
  std::fflush(stdout);
}

// SIGCHLD stays blocked while this lives so sigtimedwait wakes the moment a worker ends;
// workers start with an empty mask.
class ChildSignals {
 public:
  ChildSignals() {
    sigemptyset(&chld_);
    sigaddset(&chld_, SIGCHLD);
    sigprocmask(SIG_BLOCK, &chld_, &old_);
    posix_spawnattr_init(&attr_);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr_, &none);
    posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK);
  }
  ~ChildSignals() {
    posix_spawnattr_destroy(&attr_);
    sigprocmask(SIG_SETMASK, &old_, nullptr);
  }
  ChildSignals(const ChildSignals&) = delete;
  ChildSignals& operator=(const ChildSignals&) = delete;

  // The spawn attributes that give a worker the empty mask.
  const posix_spawnattr_t* attr() const { return &attr_; }
  // Waits until a worker ends, at most half a second.
  void wait() const {
    timespec wait{0, 500000000};
    sigtimedwait(&chld_, nullptr, &wait);
  }

 private:
  sigset_t chld_, old_;
  posix_spawnattr_t attr_;
};

// The local pool: up to `jobs` worker processes (`experiment cell DIR KEY`) over the pending
// cells in schedule order, a cell starting once the cell it reads has finished.
class LocalPool {
 public:
  LocalPool(const RunOptions& o, const CostModel& model, const std::vector<const Cell*>& pending,
            size_t total, size_t already, int jobs)
      : options_(o),
        model_(model),
        pending_(pending),
        left_(pending),
        total_(total),
        already_(already),
        jobs_(jobs),
        terminal_(isatty(STDERR_FILENO) != 0) {
    for (const Cell* c : pending) pendingKeys_.insert(c->key);
  }

  // Runs every cell that can run.
  void run() {
    const ChildSignals signals;
    t0_ = std::chrono::steady_clock::now();
    while (!left_.empty() || !running_.empty()) {
      startReady(signals);
      drawLine();
      if (running_.empty()) break;
      signals.wait();
      reapFinished();
    }
  }

  // What ran and the runner's overhead per cell (on stdout).
  void printSummary() const {
    if (terminal_) std::fprintf(stderr, "\r\033[K");
    std::printf("%zu cells run in %s", done_, duration(elapsed()).c_str());
    if (measured_ > 0) {
      const double n = static_cast<double>(measured_);
      std::printf(
          "; runner overhead per cell %.0f ms CPU (%.2f %% of the cells' CPU), %.0f ms "
          "wall (%.2f %%)",
          1000.0 * cpuOverhead_ / n, actual_ > 0 ? 100.0 * cpuOverhead_ / actual_ : 0.0,
          1000.0 * overhead_ / n, cellTime_ > 0 ? 100.0 * overhead_ / cellTime_ : 0.0);
    }
    std::printf("\n");
  }

  // True if every cell ran; else false with `error` listing the failures.
  bool result(std::string& error) {
    if (!skipped_.empty())
      failures_.push_back(std::to_string(skipped_.size()) +
                          " cells not run: they read a cell that failed");
    if (failures_.empty()) return true;
    error = std::to_string(failures_.size()) + " problem(s):";
    for (const std::string& f : failures_) error += "\n  " + f;
    return false;
  }

 private:
  struct Running {
    const Cell* cell;
    std::chrono::steady_clock::time_point started;
  };

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  // Start the first ready cells, in schedule order, on the free workers.
  void startReady(const ChildSignals& signals) {
    for (auto it = left_.begin(); it != left_.end() && static_cast<int>(running_.size()) < jobs_;) {
      const Cell* c = *it;
      if (skipped_.count(c->key)) {
        it = left_.erase(it);
        continue;
      }
      const bool ready =
          c->fromKey.empty() || !pendingKeys_.count(c->fromKey) || finished_.count(c->fromKey);
      if (!ready) {
        ++it;
        continue;
      }
      std::vector<std::string> args = {options_.worker, "experiment", "cell", options_.dir, c->key};
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, options_.worker.c_str(), nullptr, signals.attr(), argv.data(),
                      environ) != 0) {
        failures_.push_back("cannot start " + options_.worker);
        for (const std::string& k : dependents(pending_, c->key)) skipped_.insert(k);
        it = left_.erase(it);
        continue;
      }
      running_[pid] = {c, std::chrono::steady_clock::now()};
      it = left_.erase(it);
    }
  }

  // Reaps every worker that ended: a failure skips the cells that read its cell.
  void reapFinished() {
    int status = 0;
    rusage usage{};
    for (pid_t pid; (pid = wait4(-1, &status, WNOHANG, &usage)) > 0;) {
      auto r = running_.find(pid);
      if (r == running_.end()) continue;
      const Cell* c = r->second.cell;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - r->second.started)
              .count();
      running_.erase(r);
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                      fs::is_directory(cellDir(options_.dir, c->key));
      if (!ok) {
        const std::string why = WIFSIGNALED(status)
                                    ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exit code " + std::to_string(WEXITSTATUS(status));
        failures_.push_back(c->key + " (" + conditionName(*c) + ", seed " +
                            std::to_string(c->seed) + "): " + why);
        for (const std::string& k : dependents(pending_, c->key)) skipped_.insert(k);
        continue;
      }
      finished_.insert(c->key);
      ++done_;
      measure(*c, wall, usage);
      if (!options_.quiet && !terminal_) {
        std::printf("[%zu/%zu] %s seed %llu (%s): %.1f s\n", done_ + already_, total_,
                    conditionName(*c).c_str(), static_cast<unsigned long long>(c->seed),
                    c->key.c_str(), wall);
        std::fflush(stdout);
      }
    }
  }

  // The worker's own time of the cell, against the time from its start to its end here.
  void measure(const Cell& c, double wall, const rusage& usage) {
    const std::string timing = (fs::path(cellDir(options_.dir, c.key)) / "timing.json").string();
    std::string e;
    if (auto t = engine::readFile(timing, e)) {
      auto j = nlohmann::json::parse(*t, nullptr, false);
      if (!j.is_discarded() && j.contains("cell_seconds") && j.contains("cpu_seconds")) {
        const double workerCpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
        overhead_ += wall - j["cell_seconds"].get<double>();
        cpuOverhead_ += workerCpu - j["cpu_seconds"].get<double>();
        cellTime_ += j["cell_seconds"].get<double>();
        actual_ += j["cpu_seconds"].get<double>();
        predicted_ += model_.estimate(c);
        ++measured_;
      }
    }
  }

  // The progress line on a terminal: cells done, running and left, the time left by the model
  // corrected by the cells measured so far.
  void drawLine() const {
    if (options_.quiet || !terminal_) return;
    double rest = 0.0;
    for (const Cell* c : left_) rest += model_.estimate(*c);
    for (const auto& [pid, r] : running_)
      rest += std::max(
          0.0,
          model_.estimate(*r.cell) -
              std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count());
    const double correction = predicted_ > 0 ? actual_ / predicted_ : 1.0;
    std::fprintf(stderr,
                 "\rcells: %zu done, %zu running, %zu left; %s elapsed, about %s left\033[K", done_,
                 running_.size(), left_.size(), duration(elapsed()).c_str(),
                 duration(rest * correction / jobs_).c_str());
    std::fflush(stderr);
  }

  const RunOptions& options_;
  const CostModel& model_;
  const std::vector<const Cell*>& pending_;
  std::vector<const Cell*> left_;  // not started yet, in schedule order
  size_t total_, already_;         // distinct cells, and those done before this run
  int jobs_;
  bool terminal_;  // progress as a line on the terminal, else a line per cell on stdout
  std::map<pid_t, Running> running_;
  std::set<std::string> pendingKeys_, finished_, skipped_;
  std::vector<std::string> failures_;
  std::chrono::steady_clock::time_point t0_;
  // Overhead: a worker's time beyond its cell's (process start, reading cells.json, the map),
  // as wall time from start to reaping and as the worker's CPU time.
  double overhead_ = 0.0, cpuOverhead_ = 0.0, cellTime_ = 0.0, actual_ = 0.0, predicted_ = 0.0;
  size_t measured_ = 0, done_ = 0;
};

}  // namespace

bool runLocal(const RunOptions& o, const CellIndex& index, std::string& error) {
  // Every finished cell calibrates the estimate; the selected ones (--only) are run.
  CellIndex selected;
  if (!selectCells(index, o.only, selected, error)) return false;
  CostModel model;
  if (!model.calibrate(o.dir, index, o.calibrateFrom, error)) return false;
  const std::vector<const Cell*> pending =
      scheduleOrder(pendingCells(o.dir, selected), selected, model);
  std::set<std::string> distinct;
  for (const Cell& c : selected.cells) distinct.insert(c.key);
  const size_t total = distinct.size(), already = total - pending.size();
  const int jobs = std::max(1, o.jobs);
  if (!o.quiet) printPlan(index, model, pending, total, already, jobs);
  if (pending.empty() || o.dryRun) return true;
  LocalPool pool(o, model, pending, total, already, jobs);
  pool.run();
  if (!o.quiet) pool.printSummary();
  return pool.result(error);
}

namespace {

// slurm/cell.sh (task i of a stage's array runs the cell on line i + 1 of the stage's key list)
// and slurm/report.sh, both executable.
bool writeSlurmScripts(const std::string& worker, const fs::path& dir,
                       const std::string& cellScript, const std::string& reportScript,
                       std::string& error) {
  const std::string script =
      "#!/bin/sh\n"
      "# Task i of a stage's array runs the cell on line i + 1 of $1.\n"
      "KEY=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$1\")\n"
      "exec " +
      shellQuote(worker) + " experiment cell " + shellQuote(dir.string()) + " \"$KEY\"\n";
  // The status first (what is done), then the report from the finished cells.
  const std::string report = "#!/bin/sh\n" + shellQuote(worker) + " experiment status " +
                             shellQuote(dir.string()) + " || exit 1\nexec " + shellQuote(worker) +
                             " experiment report " + shellQuote(dir.string()) + "\n";
  if (!engine::writeFileAtomic(cellScript, script, error) ||
      !engine::writeFileAtomic(reportScript, report, error))
    return false;
  chmod(cellScript.c_str(), 0755);
  chmod(reportScript.c_str(), 0755);
  return true;
}

// sbatch jobs each submitted after the one before (afterok); their ids go to `submitted`.
class SlurmChain {
 public:
  SlurmChain(std::string common, std::vector<std::string>& submitted)
      : common_(std::move(common)), submitted_(submitted) {}

  // Submits `args`; false with `error` naming `what` if sbatch refused or printed no job id.
  bool submit(const std::string& args, const std::string& what, std::string& error) {
    std::string out;
    const std::string cmd =
        common_ + (previous_.empty() ? "" : " --dependency=afterok:" + previous_) + " " + args;
    if (!capture(cmd, out)) {
      error = "sbatch refused " + what + ": " + out + "(command: " + cmd + ")";
      return false;
    }
    std::string id = out.substr(0, out.find_first_of(";\n"));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
      error = "sbatch printed no job id for " + what + ": " + out;
      return false;
    }
    previous_ = id;
    submitted_.push_back(id);
    return true;
  }

  // The id of the last job submitted.
  const std::string& last() const { return previous_; }

 private:
  std::string common_;  // sbatch and the options of every job
  std::string previous_;
  std::vector<std::string>& submitted_;
};

// One stage as a job array over its key list (slurm/stage-N.keys), after the previous stage.
bool submitStage(SlurmChain& chain, const fs::path& slurm, const std::string& name, int stage,
                 const std::vector<const Cell*>& cells, const std::string& cellScript, bool quiet,
                 std::string& error) {
  std::string keys;
  for (const Cell* c : cells) keys += c->key + "\n";
  const std::string list = (slurm / ("stage-" + std::to_string(stage) + ".keys")).string();
  if (!engine::writeFileAtomic(list, keys, error)) return false;
  const std::string args =
      "--array=0-" + std::to_string(cells.size() - 1) +
      " --job-name=" + shellQuote("rlpr-" + name + "-s" + std::to_string(stage)) +
      " --output=" + shellQuote((slurm / ("stage-" + std::to_string(stage) + "-%a.out")).string()) +
      " " + shellQuote(cellScript) + " " + shellQuote(list);
  if (!chain.submit(args, "stage " + std::to_string(stage), error)) return false;
  if (!quiet)
    std::printf("stage %d: %zu cells, job array %s\n", stage, cells.size(), chain.last().c_str());
  return true;
}

}  // namespace

bool submitSlurm(const RunOptions& o, const CellIndex& index, std::vector<std::string>& submitted,
                 std::string& error) {
  submitted.clear();
  if (!onPath("sbatch")) {
    error =
        "--backend slurm needs sbatch on the PATH, and there is none: run on a login node of "
        "the cluster, or use --backend local";
    return false;
  }
  CellIndex selected;
  if (!selectCells(index, o.only, selected, error)) return false;
  std::vector<const Cell*> pending = pendingCells(o.dir, selected);
  std::map<int, std::vector<const Cell*>> stages;
  for (const Cell* c : pending) stages[c->stage].push_back(c);
  const fs::path dir = fs::absolute(o.dir);
  const fs::path slurm = dir / "slurm";
  std::error_code ec;
  fs::create_directories(slurm, ec);
  const std::string cellScript = (slurm / "cell.sh").string();
  const std::string reportScript = (slurm / "report.sh").string();
  if (!writeSlurmScripts(o.worker, dir, cellScript, reportScript, error)) return false;
  SlurmChain chain("sbatch --parsable --chdir=" + shellQuote(fs::current_path().string()) +
                       (o.slurmArgs.empty() ? "" : " " + o.slurmArgs),
                   submitted);
  const std::string name = index.experiments.size() == 1 ? index.experiments[0].name : "all";
  for (const auto& [stage, cells] : stages)
    if (!submitStage(chain, slurm, name, stage, cells, cellScript, o.quiet, error)) return false;
  const std::string args = "--job-name=" + shellQuote("rlpr-" + name + "-report") +
                           " --output=" + shellQuote((slurm / "report.out").string()) + " " +
                           shellQuote(reportScript);
  if (!chain.submit(args, "the report job", error)) return false;
  if (!o.quiet)
    std::printf(
        "report job %s (after the last stage) writes the status to %s and %s/report.md; "
        "rlpr-lab experiment status %s reads the folder meanwhile\n",
        chain.last().c_str(), (slurm / "report.out").c_str(), o.dir.c_str(), o.dir.c_str());
  return true;
}

}  // namespace lab::experiment
