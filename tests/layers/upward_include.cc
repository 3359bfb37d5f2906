// Compiled by tests/CMakeLists.txt (Layers.*) against two layers' include
// roots (build/layers/LAYER/, CMakeLists.txt): a private header of sim is
// found from sim's root and not from grid's, which sits below sim.
#include "sim/energy_guard.h"
