// How far a rebuilt (low-dimensional) motion is from the original (dissertation 3.5, Tables 3.2-3.3), and how
// unnatural its postures are (links that stretch or shrink away from the body model, Figures 3.8-3.9).
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct ReconstructionError {
  // Σ over frames and the four end effectors (hands, feet: the mean of their markers) of the 3D distance
  // between rebuilt and original, millimetres (Tables 3.2-3.3).
  double end_effector_accumulated_mm = 0;
  double end_effector_mean_mm = 0;  // the same per frame and end effector
  double marker_mean_mm = 0;        // mean 3D distance over every marker and frame, millimetres
  double marker_max_mm = 0;
};

// original, rebuilt: #frames by 3·33 in body-model order, metres (the same frames). kInvalidArgument when the
// shapes differ or are not 3·33 wide; kEmptyInput without frames.
Result<ReconstructionError> reconstruction_error(const MatrixRX& original, const MatrixRX& rebuilt);

// Per frame and marker, (|child - parent| - L) / L with L the body model's limb length (the parent of a
// level-one marker is the body centre, the mean of the waist markers): #frames by 33. 0 for a normalised
// motion; a rebuilt motion departs from it where its posture is unnatural (for colouring the links).
MatrixRX link_length_deviation(const MatrixRX& body_positions);

// The mean of |link_length_deviation| over frames and markers, without the per-frame matrix.
double mean_link_length_deviation(const MatrixRX& body_positions);

}  // namespace keypose
