#pragma once

#include <CLI/CLI.hpp>

namespace vnect::app {

// --height-from-floor, the same in `vnect run` and `vnect fit` (fitting/height_from_floor.h).
inline void AddHeightFromFloorFlag(CLI::App& app, bool* height_from_floor) {
  app.add_flag("--height-from-floor", *height_from_floor,
               "measure the person's height from the known floor (--camera-height-mm and "
               "--camera-pitch-deg, or the camera file's floor) and rescale the skeleton to it "
               "once known; --person-height-mm is then the first guess");
}

}  // namespace vnect::app
