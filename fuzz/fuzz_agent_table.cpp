// libFuzzer target: the table file agent.bin (rl::parseAgent). The first input byte selects
// the expected schema (bit 0: le-RLPR or metric) and whether the harness repairs the envelope
// (bit 1: file size and FNV-1a checksum recomputed, so that mutations reach the tables instead
// of stopping at the checksum); the rest is the file. Properties: never a crash; errors name
// the file; an accepted table serialises to bytes that load again and serialise identically.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "fuzz/fuzz_util.h"
#include "rl/observers.h"
#include "rl/table_io.h"

namespace {

constexpr size_t kMagicBytes = 8, kSizeOffset = 12, kChecksumBytes = 8;

uint64_t fnv1a(const char* p, size_t n) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}

void repairEnvelope(std::string& b) {
  if (b.size() < kSizeOffset + 8 + kChecksumBytes) return;
  const uint64_t size = b.size();
  for (int i = 0; i < 8; ++i) b[kSizeOffset + i] = static_cast<char>((size >> (8 * i)) & 0xff);
  const uint64_t sum = fnv1a(b.data(), b.size() - kChecksumBytes);
  for (int i = 0; i < 8; ++i)
    b[b.size() - kChecksumBytes + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
}

const rl::Schema& schemaOf(const char* repr) {
  std::string error;
  static std::unique_ptr<rl::Observer> le = rl::makeObserver("le-rlpr", {}, error);
  static std::unique_ptr<rl::Observer> metric = rl::makeObserver("metric", {}, error);
  return std::string(repr) == "metric" ? metric->schema() : le->schema();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const rl::Schema& schema = schemaOf((data[0] & 1) ? "metric" : "le-rlpr");
  std::string bytes = fuzz::asString(data + 1, size - 1);
  if (data[0] & 2) repairEnvelope(bytes);
  static_assert(kMagicBytes + 4 == kSizeOffset);
  std::string error;
  std::unique_ptr<rl::Agent> agent = rl::parseAgent(bytes, "agent.bin", schema, "", error);
  if (!agent) {
    fuzz::require(error.rfind("agent.bin: ", 0) == 0, "a table error names the file", error);
    return 0;
  }
  const std::string once = rl::serializeAgent(*agent, "fuzz");
  std::unique_ptr<rl::Agent> back = rl::parseAgent(once, "again.bin", schema, "fuzz", error);
  fuzz::require(back != nullptr, "a written table loads", error);
  fuzz::require(rl::serializeAgent(*back, "fuzz") == once, "a written table round-trips");
  return 0;
}
