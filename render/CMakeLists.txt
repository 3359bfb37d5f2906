# Off-screen rendering of FrameSnapshots (OSMesa, libpng, giflib, FreeType).
# Filled in by the rendering work (issue 5).
