// libFuzzer target: a scenario file's text through the real reader (depth cap, strict keys, every
// range check). A text that reads must also write back and read again to the same JSON.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const wmr::Scenario s = wmr::scenarioFromJson(wmr::parseJsonText(text));
    const nlohmann::json written = wmr::scenarioToJson(s);
    if (wmr::scenarioToJson(wmr::scenarioFromJson(written)) != written) __builtin_trap();  // a round trip must hold
  } catch (const std::invalid_argument&) {
    // One clear line for the user: what a bad file must give.
  }
  return 0;
}
