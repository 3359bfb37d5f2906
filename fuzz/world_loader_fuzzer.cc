// libFuzzer target for the world loader: any text is either a WorldDef or an
// InputError. Any other exception, a crash, a sanitizer report or a hang is a
// finding (see docs/ROBUSTNESS.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "dynav/input_error.h"
#include "dynav/world_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // scripts/fuzz.sh runs from the repository root, so "maps/arena.map"
    // resolves to worlds/maps/arena.map.
    const dynav::WorldDef world = dynav::LoadWorldFromString(text, "worlds/fuzz.yaml");
    if (world.planners.empty() || world.runs < 1 || world.max_ticks < 1) std::abort();
  } catch (const dynav::InputError&) {
    // The expected outcome for bad input.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "world loader threw a non-InputError exception: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "world loader threw a non-standard exception\n");
    std::abort();
  }
  return 0;
}
