// What lowDim and lowDimModel share: reading their args (the takes, dims and approach) and writing the parts
// of their results (a take's cycle summary, a rebuilt cycle, the eigen-space points, ρ and the prototype).
#pragma once

#include <string>
#include <vector>

#include "bindings/js_convert.h"
#include "core/lowdim/compare_prototypes.h"
#include "core/lowdim/rebuild_cycle.h"

namespace keypose::bindings {

struct LowDimRequest {
  std::vector<LowDimTake> takes;
  std::vector<double> fps;  // [take]
  std::vector<int> dims;    // as asked (each >= 1)
  LowDimOptions options;    // approach and max_dims = the largest asked
};

// args = {takes: [{positions, fps, keyposeFrames, cycle?, name?}], dims, approach}; `function_name` starts
// every message. Returns "" or the message of an invalid_argument (empty takes: kEmptyInput via `empty`).
std::string read_low_dim_request(const val& args, const char* function_name, LowDimRequest& out, bool& empty);

// An Int32Array or an array of integers; false otherwise.
bool read_ints(const val& v, std::vector<int>& out);

val ints_to_js(const std::vector<int>& v);

// {name, cycle: {start, end, period, score}, fps, keyposeFrames, uniformFrames}
val take_summary(const TakeComparison& take, double fps);

// Sets on `out` the cycle's arrays: original, keypose and uniform (one Float32Array per dims entry, when the
// rebuild kept frames), endEffectorError and markerError ({keypose, uniform}: Float64Array per dims entry),
// eigenCurve and eigenCurveUniform (#frames·3, the cycle in each prototype's eigen space).
Result<bool> set_cycle(const PrototypeComparison& comparison, const TakeComparison& take,
                       const CycleRebuild& rebuild, val& out);

// Sets the parts common to both results: dims (as used), maxDims, variance, eigenKeyposes,
// eigenUniformPoses, eigenAxes and prototype.
Result<bool> set_model_parts(const PrototypeComparison& comparison, const std::vector<int>& dims, val& out);

// Each asked K' clipped to what the prototypes offer.
std::vector<int> clipped_dims(const PrototypeComparison& comparison, std::vector<int> dims);

}  // namespace keypose::bindings
