// libFuzzer target: a run folder's config.json (lab::configFromJson). Properties: never a crash;
// errors name the file; an accepted configuration written by configToJson reads back to the
// same text.
#include <cstddef>
#include <cstdint>

#include "app/lab/config.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lab::TrainConfig config;
  std::string error;
  if (!lab::configFromJson(fuzz::asString(data, size), "config.json", config, error)) {
    fuzz::require(error.rfind("config.json", 0) == 0, "a config error names the file", error);
    return 0;
  }
  const std::string text = lab::configToJson(config);
  lab::TrainConfig back;
  std::string again;
  fuzz::require(lab::configFromJson(text, "canonical.json", back, again),
                "the canonical text of an accepted config parses", again + "\n" + text);
  fuzz::require(lab::configToJson(back) == text, "the canonical text round-trips", text);
  lab::TrainConfig resolved = config;
  (void)lab::resolveConfig(resolved, error);
  return 0;
}
