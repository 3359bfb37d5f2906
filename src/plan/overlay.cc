#include "dynav/overlay.h"

namespace dynav {

const char* OverlayKindName(OverlayKind kind) {
  switch (kind) {
    case OverlayKind::kCells:
      return "cells";
    case OverlayKind::kPaths:
      return "paths";
    case OverlayKind::kDisks:
      return "disks";
  }
  return "cells";
}

}  // namespace dynav
