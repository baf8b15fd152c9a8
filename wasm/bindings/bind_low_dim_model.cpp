// The Eigen motion view's calls: the model is computed once and kept in the module (a handle), and only what
// the view shows crosses to the page.
//
// lowDimModel(args) — args as lowDim's plus show: the index of the take to rebuild (default 0) →
//   {ok, handle, dims, maxDims, variance, takes: [{name, cycle, fps, keyposeFrames, uniformFrames}],
//    eigenKeyposes, eigenUniformPoses, eigenAxes, prototype,
//    shown: {take, original, keypose: [Float32Array per dims], uniform, endEffectorError, markerError,
//            eigenCurve, eigenCurveUniform}}
// lowDimRebuild({handle, take, dims?}) → {ok, take, dims (as used; default the model's), original, keypose,
//   uniform, endEffectorError, markerError, eigenCurve, eigenCurveUniform}: another take or other dimensions
//   from the kept prototypes, without recomputing them.
// lowDimRelease(handle) → {ok}: forgets a model. At most kKeptModels are kept: a newer one pushes out the
//   oldest, so a page that forgets to release cannot fill the heap.
#include <map>

#include <emscripten/bind.h>

#include "bindings/low_dim_convert.h"
#include "core/lowdim/prepare_comparison.h"

namespace keypose::bindings {
namespace {

constexpr std::size_t kKeptModels = 4;

struct KeptModel {
  PrototypeComparison comparison;
  std::vector<double> fps;
  std::vector<int> dims;  // as used
};

std::map<int, KeptModel>& kept_models() {
  static std::map<int, KeptModel> models;
  return models;
}

// Sets on `out` the rebuilt cycle of one take of a kept model: take, dims, original, keypose, uniform, ...
Result<bool> set_shown_cycle(const KeptModel& model, int take, const std::vector<int>& dims,
                             const char* function_name, val& out) {
  auto rebuild = rebuild_cycle(model.comparison, take, dims);
  if (!rebuild)
    return make_error(rebuild.error().code, std::string(function_name) + ": " + rebuild.error().message);
  out.set("take", take);
  out.set("dims", ints_to_js(dims));
  return set_cycle(model.comparison, model.comparison.takes[take], *rebuild, out);
}

val low_dim_model_js(const val& args) {
  LowDimRequest request;
  bool empty = false;
  const std::string problem = read_low_dim_request(args, "lowDimModel", request, empty);
  if (empty) return error_object(make_error(ErrorCode::kEmptyInput, problem));
  if (!problem.empty()) return invalid_argument(problem);
  int show = 0;
  OptionReader read(args, "lowDimModel");
  read.integer("show", show, Range::between(0, static_cast<double>(request.takes.size()) - 1));
  if (!read.ok()) return error_object(read.error());
  auto result = prepare_comparison(request.takes, request.options);
  if (!result) return error_object(result.error());

  static int next_handle = 1;
  auto& models = kept_models();
  while (models.size() >= kKeptModels) models.erase(models.begin());
  const int handle = next_handle++;
  KeptModel& model = models[handle];
  model.comparison = std::move(result).value();
  model.fps = std::move(request.fps);
  model.dims = clipped_dims(model.comparison, request.dims);
  const PrototypeComparison& c = model.comparison;

  val shown = val::object();
  auto set = set_shown_cycle(model, show, model.dims, "lowDimModel", shown);
  if (!set) {
    models.erase(handle);
    return error_object(set.error());
  }
  val takes_out = val::array();
  for (size_t i = 0; i < c.takes.size(); ++i)
    takes_out.call<void>("push", take_summary(c.takes[i], model.fps[i]));
  val out = ok_object();
  auto parts = set_model_parts(c, model.dims, out);
  if (!parts) {
    models.erase(handle);
    return error_object(parts.error());
  }
  out.set("handle", handle);
  out.set("takes", takes_out);
  out.set("shown", shown);
  return out;
}

val low_dim_rebuild_js(const val& args) {
  if (args.isUndefined() || args.isNull() || args.typeOf().as<std::string>() != "object")
    return invalid_argument("lowDimRebuild(args): args must be an object {handle, take, dims?}");
  int handle = 0, take = 0;
  OptionReader read(args, "lowDimRebuild");
  read.integer("handle", handle, Range::at_least(1)).integer("take", take, Range::at_least(0));
  if (!read.ok()) return error_object(read.error());
  const auto found = kept_models().find(handle);
  if (found == kept_models().end())
    return invalid_argument("lowDimRebuild: model " + std::to_string(handle) +
                            " is not kept (released, or pushed out by newer ones): compute it again");
  const KeptModel& model = found->second;
  if (take >= static_cast<int>(model.comparison.takes.size()))
    return invalid_argument("lowDimRebuild: take " + std::to_string(take) + " is outside the model's " +
                            std::to_string(model.comparison.takes.size()) + " takes");
  std::vector<int> dims = model.dims;
  const val dims_js = args["dims"];
  if (!dims_js.isUndefined() && !dims_js.isNull()) {
    if (!read_ints(dims_js, dims) || dims.empty())
      return invalid_argument("lowDimRebuild: args.dims must be a non-empty Int32Array of dimension counts");
    for (int d : dims)
      if (d < 1)
        return invalid_argument("lowDimRebuild: args.dims holds " + std::to_string(d) +
                                ", each must be >= 1");
    dims = clipped_dims(model.comparison, dims);
  }
  val out = ok_object();
  auto set = set_shown_cycle(model, take, dims, "lowDimRebuild", out);
  if (!set) return error_object(set.error());
  return out;
}

val low_dim_release_js(const val& handle) {
  if (!handle.isNumber()) return invalid_argument("lowDimRelease(handle): handle must be a number");
  kept_models().erase(handle.as<int>());
  return ok_object();
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_low_dim_model) {
  emscripten::function("lowDimModel", &keypose::bindings::low_dim_model_js);
  emscripten::function("lowDimRebuild", &keypose::bindings::low_dim_rebuild_js);
  emscripten::function("lowDimRelease", &keypose::bindings::low_dim_release_js);
}
