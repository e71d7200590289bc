// libFuzzer target: report::LoadSuiteString on arbitrary bytes. Scenario files named by the
// input resolve against the bundled scenarios/ folder, so valid suites reach the scenario
// loading and planner configuration paths too.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "report/suite_io.h"

#ifndef DEPBENCH_SOURCE_DIR
#error "DEPBENCH_SOURCE_DIR must name the repository root"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  depbench::report::Suite suite;
  std::string error;
  if (!depbench::report::LoadSuiteString(text, "fuzz_suite.yaml",
                                         DEPBENCH_SOURCE_DIR "/scenarios/suites", &suite,
                                         &error)) {
    if (error.empty() || error.find('\n') != std::string::npos) {
      std::fprintf(stderr, "bad error message: '%s'\n", error.c_str());
      std::abort();
    }
  }
  return 0;
}
