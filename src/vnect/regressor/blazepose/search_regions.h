#pragma once

#include <vector>

#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose {

// Where the detector looks for several people: the whole image (letterboxed, as MediaPipe does),
// then squares of the image's short side along its long side, each overlapping the next by at
// least half its side, so a person narrower than half the short side lies whole inside one.
// The detector sees its 224-pixel input: a person under about a third of the height of a wide
// frame is too small for it in the whole image (the basketball video's players, 250 of 720 rows,
// score under 0.5), but not in a square of that height. A square image is searched whole only.
std::vector<RotatedRect> SearchRegions(int image_width, int image_height);

// A detection normalised to an axis-aligned `region` of the image (pixels), normalised to the
// whole image instead.
PoseDetection DetectionInImage(const PoseDetection& in_region, const RotatedRect& region,
                               int image_width, int image_height);

}  // namespace vnect::blazepose
