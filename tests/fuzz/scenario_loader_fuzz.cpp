// libFuzzer target: sim::LoadScenarioString on arbitrary bytes. A valid result must also
// survive the writer and read back equal (the loader's round-trip promise), so the fuzzer
// checks more than "did not crash".
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

#include "sim/scenario.h"
#include "sim/scenario_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  depbench::sim::Scenario s;
  std::string error;
  if (!depbench::sim::LoadScenarioString(text, "fuzz.yaml", &s, &error)) {
    // Failure must explain itself in one line.
    if (error.empty() || error.find('\n') != std::string::npos) {
      std::fprintf(stderr, "bad error message: '%s'\n", error.c_str());
      std::abort();
    }
    return 0;
  }
  const std::string yaml = depbench::sim::WriteScenarioYaml(s);
  depbench::sim::Scenario back;
  if (!depbench::sim::LoadScenarioString(yaml, "roundtrip.yaml", &back, &error)) {
    std::fprintf(stderr, "written scenario does not load: %s\n%s\n", error.c_str(), yaml.c_str());
    std::abort();
  }
  if (depbench::sim::WriteScenarioYaml(back) != yaml) {
    std::fprintf(stderr, "round trip changed the scenario\n");
    std::abort();
  }
  return 0;
}
