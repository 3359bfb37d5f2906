// libFuzzer target for the MovingAI `.map` parser: any text is either a map
// whose cell arrays match its size or an InputError. Anything else is a
// finding (see docs/ROBUSTNESS.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dynav/movingai.h"
#include "only_input_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ExpectOnlyInputErrors("map parser", [&] {
    const dynav::MovingAiMap map = dynav::ParseMovingAiMap(text, "fuzz.map");
    const std::size_t cells = static_cast<std::size_t>(map.width) * map.height;
    if (map.width < 1 || map.height < 1 || map.width > dynav::kMaxMovingAiSide ||
        map.height > dynav::kMaxMovingAiSide || map.file_blocked.size() != cells ||
        map.arena_blocked.size() != cells)
      std::abort();
  });
  return 0;
}
