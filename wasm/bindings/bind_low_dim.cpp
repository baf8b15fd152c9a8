// lowDim(args) → the low-dimensional motion experiment of dissertation 3.4-3.5 for the app: one cycle of each
// take normalised, eigen prototypes from the cycles' keyposes and from as many uniformly spaced poses, every
// cycle rebuilt with each asked number of dimensions, the eigen space and the end-effector errors.
// The study calls it (it needs every chosen take rebuilt); the Eigen motion view asks lowDimModel for only
// what it shows (bind_low_dim_model.cpp).
//
// args = {takes: [{positions: Float32Array #frames·99, fps, keyposeFrames: Int32Array ascending,
//                  cycle?: {start, end}, excerptKeyposes?: N (no cycle: keypose_excerpt), name?}],
//         dims: Int32Array, approach: 1|2}
// result = {ok, dims: Int32Array (as used: each clipped to maxDims), maxDims, variance: {keypose, uniform},
//   takes: [{cycle: {start, end, period, score}, fps, keyposeFrames, uniformFrames, original,
//            keypose: [Float32Array per dims], uniform: [...], endEffectorError: {keypose, uniform},
//            markerError: {keypose, uniform}, eigenCurve, eigenCurveUniform}],
//   eigenKeyposes: {points, take, order}, eigenUniformPoses: {points, take, order}, eigenAxes: [3 names],
//   prototype: {approach, mean, components (#components·dim, row-major), eigenvalues, componentCount, dim}}
#include <emscripten/bind.h>

#include "bindings/low_dim_convert.h"
#include "core/lowdim/prepare_comparison.h"

namespace keypose::bindings {
namespace {

val low_dim_js(const val& args) {
  LowDimRequest request;
  bool empty = false;
  const std::string problem = read_low_dim_request(args, "lowDim", request, empty);
  if (empty) return error_object(make_error(ErrorCode::kEmptyInput, problem));
  if (!problem.empty()) return invalid_argument(problem);
  auto result = prepare_comparison(request.takes, request.options);
  if (!result) return error_object(result.error());
  const PrototypeComparison& c = *result;
  const std::vector<int> dims = clipped_dims(c, request.dims);

  val takes_out = val::array();
  for (size_t i = 0; i < c.takes.size(); ++i) {
    auto rebuild = rebuild_cycle(c, static_cast<int>(i), dims);
    if (!rebuild) return error_object(rebuild.error());
    val take = take_summary(c.takes[i], request.fps[i]);
    auto set = set_cycle(c, c.takes[i], *rebuild, take);
    if (!set) return error_object(set.error());
    takes_out.call<void>("push", take);
  }
  val out = ok_object();
  auto parts = set_model_parts(c, dims, out);
  if (!parts) return error_object(parts.error());
  out.set("takes", takes_out);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_low_dim) {
  emscripten::function("lowDim", &keypose::bindings::low_dim_js);
}
