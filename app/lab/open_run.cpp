#include "app/lab/open_run.h"

#include "app/lab/checkpoint.h"

namespace lab {

TrainConfig overriddenConfig(const TrainConfig& config, const RunOverrides& overrides) {
  TrainConfig c = config;
  if (!overrides.map.empty()) c.map = overrides.map;
  if (overrides.seed) c.seed = *overrides.seed;
  if (overrides.evalStarts) c.eval.starts = *overrides.evalStarts;
  if (overrides.evalSeed) c.eval.seed = *overrides.evalSeed;
  return c;
}

std::unique_ptr<Session> openRun(const std::string& dir, const RunOverrides& overrides,
                                 std::string& error) {
  LoadedRun run;
  if (!loadRunFolder(dir, run, error)) return nullptr;
  const TrainConfig c = overriddenConfig(run.config, overrides);
  // The run folder's own map copy unless another map is asked for.
  engine::Map map;
  if (overrides.map.empty())
    map = std::move(run.map);
  else if (!loadConfigMap(c.map, map, error))
    return nullptr;
  return startRun(map, c, error, std::move(run.agent));
}

std::unique_ptr<Session> openInterruptedRun(const std::string& dir, TrainResult& done,
                                            std::string& error) {
  TrainConfig c;
  engine::Map map;
  if (!loadRunStart(dir, c, map, error)) return nullptr;
  auto session = startRun(map, c, error);
  if (!session) return nullptr;
  done = TrainResult{};
  if (hasCheckpoint(dir) && !restoreCheckpoint(dir, *session, done, error)) return nullptr;
  return session;
}

}  // namespace lab
