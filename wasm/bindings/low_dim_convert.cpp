#include "bindings/low_dim_convert.h"

#include <algorithm>
#include <cmath>

#include "core/lowdim/eigen_space_points.h"
#include "core/lowdim/sample_poses.h"

namespace keypose::bindings {
namespace {

bool is_array(const val& v) {
  return val::global("Array").call<bool>("isArray", v);
}

bool is_integer(const val& v) {
  return v.isNumber() && std::isfinite(v.as<double>()) && std::floor(v.as<double>()) == v.as<double>();
}

// One take of args.takes, or an error message naming it.
std::string read_take(const val& t, const std::string& function_name, int index, LowDimTake& out) {
  const std::string where = function_name + ": takes[" + std::to_string(index) + "]";
  if (t.isUndefined() || t.isNull() || t.typeOf().as<std::string>() != "object")
    return where + " is not an object";
  out.name = "takes[" + std::to_string(index) + "]";
  OptionReader read(t, where);
  read.text("name", out.name);
  if (!read.ok()) return read.error().message;
  const std::string named = where + " ('" + out.name + "')";
  auto positions = body_positions_from_js(t["positions"], t["fps"], named);
  if (!positions) return positions.error().message;
  out.positions = std::move(*positions);
  if (!out.positions.allFinite()) return named + ".positions contains non-finite values";
  if (!read_ints(t["keyposeFrames"], out.keypose_frames))
    return named + ".keyposeFrames must be an Int32Array of frames";
  for (size_t i = 0; i < out.keypose_frames.size(); ++i) {
    const int f = out.keypose_frames[i];
    if (f < 0 || f >= out.positions.rows())
      return named + ".keyposeFrames[" + std::to_string(i) + "] = " + std::to_string(f) + " is outside the " +
             std::to_string(out.positions.rows()) + " frames";
    if (i > 0 && f <= out.keypose_frames[i - 1])
      return named + ".keyposeFrames must be strictly ascending (entry " + std::to_string(i) + ")";
  }
  const val cycle = t["cycle"];
  if (!cycle.isUndefined() && !cycle.isNull()) {
    if (cycle.typeOf().as<std::string>() != "object" || !is_integer(cycle["start"]) ||
        !is_integer(cycle["end"]))
      return named + ".cycle must be {start, end} in whole frames";
    out.cycle = CycleRange{cycle["start"].as<int>(), cycle["end"].as<int>()};
  }
  const val excerpt = t["excerptKeyposes"];
  if (!excerpt.isUndefined() && !excerpt.isNull()) {
    if (!is_integer(excerpt) || excerpt.as<int>() < 2)
      return named + ".excerptKeyposes must be a whole number >= 2";
    out.excerpt_keyposes = excerpt.as<int>();
  }
  return "";
}

// Points of several takes' sampled poses in eigen space: {points: #poses·3, take, order}.
struct SpacePoints {
  std::vector<double> points;
  std::vector<int> take, order;
  val to_js() const {
    val out = val::object();
    out.set("points", float32_from(points));
    out.set("take", ints_to_js(take));
    out.set("order", ints_to_js(order));
    return out;
  }
};

Result<bool> add_space_points(const EigenPrototype& prototype, const TakeComparison& take, int take_index,
                              const std::vector<int>& frames, SpacePoints& out) {
  auto points = eigen_space_points(prototype, gather_poses(take.normalized, frames, take.cycle.start_frame));
  if (!points) return points.error();
  for (Eigen::Index r = 0; r < points->rows(); ++r) {
    for (int c = 0; c < 3; ++c) out.points.push_back((*points)(r, c));
    out.take.push_back(take_index);
    out.order.push_back(static_cast<int>(r));
  }
  return true;
}

val prototype_object(const EigenPrototype& p) {
  val out = val::object();
  out.set("approach", static_cast<int>(p.approach));
  out.set("mean", float32_from(p.mean.data(), static_cast<std::size_t>(p.mean.size())));
  // Column-major 3N by C is, in memory, C rows of 3N: the row-major #components·dim the contract asks.
  out.set("components", float32_from(p.components.data(), static_cast<std::size_t>(p.components.size())));
  out.set("componentCount", static_cast<int>(p.components.cols()));
  out.set("dim", static_cast<int>(p.components.rows()));
  out.set("eigenvalues", float64_from(std::vector<double>(p.eigenvalues.data(),
                                                          p.eigenvalues.data() + p.eigenvalues.size())));
  return out;
}

// ρ for K' = 1..count.
val variance_object(const PrototypeComparison& c, int count) {
  const std::vector<double> k = explained_variance(c.keypose_prototype);
  const std::vector<double> u = explained_variance(c.uniform_prototype);
  val out = val::object();
  out.set("keypose", float64_from(std::vector<double>(k.begin(), k.begin() + count)));
  out.set("uniform", float64_from(std::vector<double>(u.begin(), u.begin() + count)));
  return out;
}

}  // namespace

bool read_ints(const val& v, std::vector<int>& out) {
  if (is_typed_array(v, "Int32Array")) {
    out = emscripten::convertJSArrayToNumberVector<int>(v);
    return true;
  }
  if (!is_array(v)) return false;
  const int n = v["length"].as<int>();
  out.clear();
  for (int i = 0; i < n; ++i) {
    if (!is_integer(v[i])) return false;
    out.push_back(v[i].as<int>());
  }
  return true;
}

val ints_to_js(const std::vector<int>& v) {
  const std::vector<std::int32_t> i32(v.begin(), v.end());
  return copy_to_js(i32);
}

std::string read_low_dim_request(const val& args, const char* function_name, LowDimRequest& out,
                                 bool& empty) {
  const std::string name = function_name;
  empty = false;
  if (args.isUndefined() || args.isNull() || args.typeOf().as<std::string>() != "object")
    return name + "(args): args must be an object {takes, dims, approach}";
  const val takes_js = args["takes"];
  if (!is_array(takes_js)) return name + ": args.takes must be an array of takes";
  const int take_count = takes_js["length"].as<int>();
  if (take_count == 0) {
    empty = true;
    return name + ": args.takes is empty";
  }
  if (!read_ints(args["dims"], out.dims) || out.dims.empty())
    return name + ": args.dims must be a non-empty Int32Array of dimension counts";
  for (int d : out.dims)
    if (d < 1) return name + ": args.dims holds " + std::to_string(d) + ", each must be >= 1";
  int approach = 1;
  OptionReader read(args, name);
  read.integer("approach", approach, Range::between(1, 2));
  if (!read.ok()) return read.error().message;
  out.takes.resize(take_count);
  out.fps.resize(take_count);
  for (int i = 0; i < take_count; ++i) {
    const std::string problem = read_take(takes_js[i], name, i, out.takes[i]);
    if (!problem.empty()) return problem;
    out.fps[i] = takes_js[i]["fps"].as<double>();
  }
  out.options.approach = approach == 2 ? PrototypeApproach::kPerAxis : PrototypeApproach::kJoint;
  out.options.max_dims = *std::max_element(out.dims.begin(), out.dims.end());
  return "";
}

std::vector<int> clipped_dims(const PrototypeComparison& comparison, std::vector<int> dims) {
  for (int& d : dims) d = std::min(d, comparison.max_dims);  // fewer poses than asked: the most there are
  return dims;
}

val take_summary(const TakeComparison& t, double fps) {
  val cycle = val::object();
  cycle.set("start", t.cycle.start_frame);
  cycle.set("end", t.cycle.end_frame);
  cycle.set("period", t.cycle_period);
  cycle.set("score", t.cycle_score);
  cycle.set("source", std::string(t.cycle_source == CycleSource::kMarked  ? "marked"
                                  : t.cycle_source == CycleSource::kFound ? "found"
                                                                          : "excerpt"));
  val out = val::object();
  out.set("name", t.name);
  out.set("cycle", cycle);
  out.set("fps", fps);
  out.set("keyposeFrames", ints_to_js(t.keypose_frames));
  out.set("uniformFrames", ints_to_js(t.uniform_frames));
  return out;
}

Result<bool> set_cycle(const PrototypeComparison& c, const TakeComparison& t, const CycleRebuild& rebuild,
                       val& out) {
  val keypose = val::array(), uniform = val::array();
  for (const MatrixRX& m : rebuild.keypose) keypose.call<void>("push", float32_from(m));
  for (const MatrixRX& m : rebuild.uniform) uniform.call<void>("push", float32_from(m));
  std::vector<double> ee_k, ee_u, marker_k, marker_u;
  for (const DimsErrors& e : rebuild.errors) {
    ee_k.push_back(e.keypose.end_effector_accumulated_mm);
    ee_u.push_back(e.uniform.end_effector_accumulated_mm);
    marker_k.push_back(e.keypose.marker_mean_mm);
    marker_u.push_back(e.uniform.marker_mean_mm);
  }
  auto curve = eigen_space_points(c.keypose_prototype, t.normalized);
  if (!curve) return curve.error();
  auto uniform_curve = eigen_space_points(c.uniform_prototype, t.normalized);
  if (!uniform_curve) return uniform_curve.error();
  val ee = val::object();
  ee.set("keypose", float64_from(ee_k));
  ee.set("uniform", float64_from(ee_u));
  val marker = val::object();
  marker.set("keypose", float64_from(marker_k));
  marker.set("uniform", float64_from(marker_u));
  out.set("original", float32_from(t.normalized));
  out.set("keypose", keypose);
  out.set("uniform", uniform);
  out.set("endEffectorError", ee);
  out.set("markerError", marker);
  out.set("eigenCurve", float32_from(*curve));
  out.set("eigenCurveUniform", float32_from(*uniform_curve));  // the same in the uniform prototype's space
  return true;
}

Result<bool> set_model_parts(const PrototypeComparison& c, const std::vector<int>& dims, val& out) {
  SpacePoints eigen_keyposes, eigen_uniform;
  for (size_t i = 0; i < c.takes.size(); ++i) {
    const TakeComparison& t = c.takes[i];
    auto k = add_space_points(c.keypose_prototype, t, static_cast<int>(i), t.keypose_frames, eigen_keyposes);
    if (!k) return k.error();
    auto u = add_space_points(c.uniform_prototype, t, static_cast<int>(i), t.uniform_frames, eigen_uniform);
    if (!u) return u.error();
  }
  const int variance_count = std::min(c.keypose_prototype.max_dims(), c.uniform_prototype.max_dims());
  val axis_names = val::array();
  for (const auto& a : eigen_space_axis_names(c.approach)) axis_names.call<void>("push", a);
  out.set("dims", ints_to_js(dims));
  out.set("maxDims", c.max_dims);
  out.set("variance", variance_object(c, variance_count));
  out.set("eigenKeyposes", eigen_keyposes.to_js());
  out.set("eigenUniformPoses", eigen_uniform.to_js());
  out.set("eigenAxes", axis_names);
  out.set("prototype", prototype_object(c.keypose_prototype));
  return true;
}

}  // namespace keypose::bindings
