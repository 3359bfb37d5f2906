// libFuzzer target for the world loader: any text is either a WorldDef or an
// InputError, and a WorldDef written back as the world as run reads back as
// the same world. Any other exception, a crash, a sanitizer report or a hang
// is a finding (see docs/ROBUSTNESS.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "only_input_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ExpectOnlyInputErrors("world loader", [&] {
    // scripts/fuzz.sh runs from the repository root, so "maps/arena.map"
    // resolves to worlds/maps/arena.map.
    const dynav::WorldDef world = dynav::LoadWorldFromString(text, "worlds/fuzz.yaml");
    if (world.planners.empty() || world.runs < 1 || world.max_ticks < 1) std::abort();
    const dynav::WorldDef again = dynav::LoadWorldFromString(dynav::FormatWorldYaml(world), "worlds/fuzz.yaml");
    if (!dynav::FirstDifference(world, again).name.empty()) std::abort();
  });
  return 0;
}
