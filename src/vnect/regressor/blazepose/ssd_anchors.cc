#include "vnect/regressor/blazepose/ssd_anchors.h"

#include <cmath>

namespace vnect::blazepose {

std::vector<Anchor> GenerateSsdAnchors(const SsdAnchorOptions& options) {
  std::vector<Anchor> anchors;
  const int num_layers = static_cast<int>(options.strides.size());
  int layer = 0;
  while (layer < num_layers) {
    // Consecutive layers with the same stride put their anchors on one grid, cell by cell.
    int last_same_stride = layer;
    while (last_same_stride < num_layers &&
           options.strides[last_same_stride] == options.strides[layer]) {
      ++last_same_stride;
    }
    const int anchors_per_cell = (last_same_stride - layer) * options.anchors_per_layer;
    const int stride = options.strides[layer];
    const int rows = static_cast<int>(std::ceil(1.0f * options.input_height / stride));
    const int cols = static_cast<int>(std::ceil(1.0f * options.input_width / stride));
    for (int y = 0; y < rows; ++y) {
      for (int x = 0; x < cols; ++x) {
        const Anchor anchor{(x + options.anchor_offset) * 1.0f / cols,
                            (y + options.anchor_offset) * 1.0f / rows, 1.0f, 1.0f};
        anchors.insert(anchors.end(), anchors_per_cell, anchor);
      }
    }
    layer = last_same_stride;
  }
  return anchors;
}

}  // namespace vnect::blazepose
