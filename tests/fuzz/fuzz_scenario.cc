// Fuzzes the scenario loader: the input is YAML text, then NUL-separated `--set`
// overrides. Bad input must end as a ConfigError; anything else (another exception, a
// crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.h"
#include "experiment/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<std::string> overrides;
  for (std::size_t at = nul; at != std::string::npos && at < input.size();) {
    const std::size_t next = input.find('\0', at + 1);
    overrides.push_back(input.substr(at + 1, next == std::string::npos ? next : next - at - 1));
    at = next;
  }
  try {
    const mmc::experiment::Scenario s = mmc::experiment::ParseScenario(yaml, "fuzz.yaml", overrides);
    mmc::SaveParams(s);  // what a run writes as scenario.resolved.yaml
  } catch (const mmc::ConfigError&) {
  }
  return 0;
}
