#pragma once

#include "vnect/core/hands.h"

namespace vnect::fitting {

// What the fit asks of one hand the hand landmark network gave (core/hands.h).

// The hand's length in the image, wrist to middle-finger MCP, pixels.
double HandImageLengthPx(const HandObservation& hand);

// Two hands whose landmarks lie on average within half a hand's image length of each other are one
// hand found twice: with one arm out of view, MediaPipe's two hand regions (each from its own arm's
// landmarks) can both land on the one hand in view.
bool FoundTwice(const HandObservation& a, const HandObservation& b);

}  // namespace vnect::fitting
