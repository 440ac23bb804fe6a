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
#include "engine/map/atomic_file.h"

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

bool runLocal(const RunOptions& o, const CellIndex& index, std::string& error) {
  CostModel model;
  if (!model.calibrate(o.dir, index, o.calibrateFrom, error)) return false;
  const std::vector<const Cell*> pending = scheduleOrder(pendingCells(o.dir, index), index, model);
  std::set<std::string> distinct;
  for (const Cell& c : index.cells) distinct.insert(c.key);
  const size_t total = distinct.size(), already = total - pending.size();
  const int jobs = std::max(1, o.jobs);
  double cpu = 0.0;
  for (const Cell* c : pending) cpu += model.estimate(*c);
  if (!o.quiet) {
    std::printf(
        "%zu cells (%zu done, %zu to run): estimated %s CPU, %s wall with %d jobs%s\n", total,
        already, pending.size(), duration(cpu).c_str(),
        duration(estimateWall(pending, model, jobs)).c_str(), jobs,
        model.calibratedFrom() > 0
            ? (" (calibrated on " + std::to_string(model.calibratedFrom()) + " cells)").c_str()
            : " (uncalibrated)");
    // With several experiments: what each has left, in the order they are run.
    if (index.experiments.size() > 1)
      for (const ScheduledExperiment& s : scheduleByExperiment(pending, index, model)) {
        double share = 0.0;
        for (const Cell* c : s.cells) share += model.estimate(*c);
        std::printf("  %s: %zu cells, %s CPU\n", s.name.c_str(), s.cells.size(),
                    duration(share).c_str());
      }
    std::fflush(stdout);
  }
  if (pending.empty() || o.dryRun) return true;

  // SIGCHLD stays blocked here so sigtimedwait wakes the moment a worker ends; workers start
  // with an empty mask.
  sigset_t chld, old;
  sigemptyset(&chld);
  sigaddset(&chld, SIGCHLD);
  sigprocmask(SIG_BLOCK, &chld, &old);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);

  struct Running {
    const Cell* cell;
    std::chrono::steady_clock::time_point started;
  };
  std::map<pid_t, Running> running;
  std::set<std::string> pendingKeys, finished, skipped;
  for (const Cell* c : pending) pendingKeys.insert(c->key);
  std::vector<const Cell*> left = pending;
  std::vector<std::string> failures;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  // Overhead: a worker's time beyond its cell's (process start, reading cells.json, the map),
  // as wall time from start to reaping and as the worker's CPU time.
  double overhead = 0.0, cpuOverhead = 0.0, cellTime = 0.0, actual = 0.0, predicted = 0.0;
  size_t measured = 0, done = 0;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto drawLine = [&] {
    if (o.quiet || !terminal) return;
    double rest = 0.0;
    for (const Cell* c : left) rest += model.estimate(*c);
    for (const auto& [pid, r] : running)
      rest += std::max(
          0.0,
          model.estimate(*r.cell) -
              std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count());
    const double correction = predicted > 0 ? actual / predicted : 1.0;
    std::fprintf(stderr,
                 "\rcells: %zu done, %zu running, %zu left; %s elapsed, about %s left\033[K", done,
                 running.size(), left.size(), duration(elapsed()).c_str(),
                 duration(rest * correction / jobs).c_str());
    std::fflush(stderr);
  };
  while (!left.empty() || !running.empty()) {
    // Start the first ready cells, in schedule order, on the free workers.
    for (auto it = left.begin(); it != left.end() && static_cast<int>(running.size()) < jobs;) {
      const Cell* c = *it;
      if (skipped.count(c->key)) {
        it = left.erase(it);
        continue;
      }
      const bool ready =
          c->fromKey.empty() || !pendingKeys.count(c->fromKey) || finished.count(c->fromKey);
      if (!ready) {
        ++it;
        continue;
      }
      std::vector<std::string> args = {o.worker, "experiment", "cell", o.dir, c->key};
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, o.worker.c_str(), nullptr, &attr, argv.data(), environ) != 0) {
        failures.push_back("cannot start " + o.worker);
        for (const std::string& k : dependents(pending, c->key)) skipped.insert(k);
        it = left.erase(it);
        continue;
      }
      running[pid] = {c, std::chrono::steady_clock::now()};
      it = left.erase(it);
    }
    drawLine();
    if (running.empty()) break;
    timespec wait{0, 500000000};
    sigtimedwait(&chld, nullptr, &wait);
    int status = 0;
    rusage usage{};
    for (pid_t pid; (pid = wait4(-1, &status, WNOHANG, &usage)) > 0;) {
      auto r = running.find(pid);
      if (r == running.end()) continue;
      const Cell* c = r->second.cell;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - r->second.started)
              .count();
      running.erase(r);
      const bool ok =
          WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::is_directory(cellDir(o.dir, c->key));
      if (!ok) {
        const std::string why = WIFSIGNALED(status)
                                    ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exit code " + std::to_string(WEXITSTATUS(status));
        failures.push_back(c->key + " (" + conditionName(*c) + ", seed " + std::to_string(c->seed) +
                           "): " + why);
        for (const std::string& k : dependents(pending, c->key)) skipped.insert(k);
        continue;
      }
      finished.insert(c->key);
      ++done;
      // The worker's own time of the cell, against the time from its start to its end here.
      std::string e;
      if (auto t =
              engine::readFile((fs::path(cellDir(o.dir, c->key)) / "timing.json").string(), e)) {
        auto j = nlohmann::json::parse(*t, nullptr, false);
        if (!j.is_discarded() && j.contains("cell_seconds") && j.contains("cpu_seconds")) {
          const double workerCpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
          overhead += wall - j["cell_seconds"].get<double>();
          cpuOverhead += workerCpu - j["cpu_seconds"].get<double>();
          cellTime += j["cell_seconds"].get<double>();
          actual += j["cpu_seconds"].get<double>();
          predicted += model.estimate(*c);
          ++measured;
        }
      }
      if (!o.quiet && !terminal) {
        std::printf("[%zu/%zu] %s seed %llu (%s): %.1f s\n", done + already, total,
                    conditionName(*c).c_str(), static_cast<unsigned long long>(c->seed),
                    c->key.c_str(), wall);
        std::fflush(stdout);
      }
    }
  }
  posix_spawnattr_destroy(&attr);
  sigprocmask(SIG_SETMASK, &old, nullptr);
  if (!o.quiet) {
    if (terminal) std::fprintf(stderr, "\r\033[K");
    std::printf("%zu cells run in %s", done, duration(elapsed()).c_str());
    if (measured > 0) {
      const double n = static_cast<double>(measured);
      std::printf(
          "; runner overhead per cell %.0f ms CPU (%.2f %% of the cells' CPU), %.0f ms "
          "wall (%.2f %%)",
          1000.0 * cpuOverhead / n, actual > 0 ? 100.0 * cpuOverhead / actual : 0.0,
          1000.0 * overhead / n, cellTime > 0 ? 100.0 * overhead / cellTime : 0.0);
    }
    std::printf("\n");
  }
  if (!skipped.empty())
    failures.push_back(std::to_string(skipped.size()) +
                       " cells not run: they read a cell that failed");
  if (failures.empty()) return true;
  error = std::to_string(failures.size()) + " problem(s):";
  for (const std::string& f : failures) error += "\n  " + f;
  return false;
}

bool submitSlurm(const RunOptions& o, const CellIndex& index, std::vector<std::string>& submitted,
                 std::string& error) {
  submitted.clear();
  if (!onPath("sbatch")) {
    error =
        "--backend slurm needs sbatch on the PATH, and there is none: run on a login node of "
        "the cluster, or use --backend local";
    return false;
  }
  std::vector<const Cell*> pending = pendingCells(o.dir, index);
  std::map<int, std::vector<const Cell*>> stages;
  for (const Cell* c : pending) stages[c->stage].push_back(c);
  const fs::path dir = fs::absolute(o.dir);
  const fs::path slurm = dir / "slurm";
  std::error_code ec;
  fs::create_directories(slurm, ec);
  // One task per line of a stage's key list.
  const std::string cellScript = (slurm / "cell.sh").string();
  const std::string script =
      "#!/bin/sh\n"
      "# Task i of a stage's array runs the cell on line i + 1 of $1.\n"
      "KEY=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$1\")\n"
      "exec " +
      shellQuote(o.worker) + " experiment cell " + shellQuote(dir.string()) + " \"$KEY\"\n";
  const std::string reportScript = (slurm / "report.sh").string();
  // The status first (what is done), then the report from the finished cells.
  const std::string report = "#!/bin/sh\n" + shellQuote(o.worker) + " experiment status " +
                             shellQuote(dir.string()) + " || exit 1\nexec " + shellQuote(o.worker) +
                             " experiment report " + shellQuote(dir.string()) + "\n";
  if (!engine::writeFileAtomic(cellScript, script, error) ||
      !engine::writeFileAtomic(reportScript, report, error))
    return false;
  chmod(cellScript.c_str(), 0755);
  chmod(reportScript.c_str(), 0755);
  const std::string common =
      "sbatch --parsable --chdir=" + shellQuote(fs::current_path().string()) +
      (o.slurmArgs.empty() ? "" : " " + o.slurmArgs);
  const std::string name = index.experiments.size() == 1 ? index.experiments[0].name : "all";
  std::string previous;
  auto submit = [&](const std::string& args, const std::string& what) {
    std::string out;
    const std::string cmd =
        common + (previous.empty() ? "" : " --dependency=afterok:" + previous) + " " + args;
    if (!capture(cmd, out)) {
      error = "sbatch refused " + what + ": " + out + "(command: " + cmd + ")";
      return false;
    }
    std::string id = out.substr(0, out.find_first_of(";\n"));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
      error = "sbatch printed no job id for " + what + ": " + out;
      return false;
    }
    previous = id;
    submitted.push_back(id);
    return true;
  };
  for (const auto& [stage, cells] : stages) {
    std::string keys;
    for (const Cell* c : cells) keys += c->key + "\n";
    const std::string list = (slurm / ("stage-" + std::to_string(stage) + ".keys")).string();
    if (!engine::writeFileAtomic(list, keys, error)) return false;
    const std::string args =
        "--array=0-" + std::to_string(cells.size() - 1) +
        " --job-name=" + shellQuote("rlpr-" + name + "-s" + std::to_string(stage)) + " --output=" +
        shellQuote((slurm / ("stage-" + std::to_string(stage) + "-%a.out")).string()) + " " +
        shellQuote(cellScript) + " " + shellQuote(list);
    if (!submit(args, "stage " + std::to_string(stage))) return false;
    if (!o.quiet)
      std::printf("stage %d: %zu cells, job array %s\n", stage, cells.size(), previous.c_str());
  }
  const std::string args = "--job-name=" + shellQuote("rlpr-" + name + "-report") +
                           " --output=" + shellQuote((slurm / "report.out").string()) + " " +
                           shellQuote(reportScript);
  if (!submit(args, "the report job")) return false;
  if (!o.quiet)
    std::printf(
        "report job %s (after the last stage) writes the status to %s and %s/report.md; "
        "rlpr-lab experiment status %s reads the folder meanwhile\n",
        previous.c_str(), (slurm / "report.out").c_str(), o.dir.c_str(), o.dir.c_str());
  return true;
}

}  // namespace lab::experiment
