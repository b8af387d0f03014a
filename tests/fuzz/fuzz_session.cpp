// libFuzzer target: a session file's text through the real reader. A text that reads must also
// write back and read again to the same JSON.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/json_reader.hpp"
#include "io/session_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const wmr::Session s = wmr::sessionFromJson(wmr::parseJsonText(text));
    const nlohmann::json written = wmr::sessionToJson(s);
    if (wmr::sessionToJson(wmr::sessionFromJson(written)) != written) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
