#include "core/body/body_model.h"

#include <cassert>
#include <map>

#include <nlohmann/json.hpp>

namespace keypose {

extern const char* const kBodyModelJson;

namespace {

std::vector<int> indices_of(const BodyModel& model, const nlohmann::json& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    const int i = model.index_of(n.get<std::string>());
    assert(i >= 0 && "body-model.json names an unknown marker");
    out.push_back(i);
  }
  return out;
}

Eigen::Vector3d mean_rest(const BodyModel& model, const std::vector<int>& idx) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : idx) sum += model.markers[i].rest;
  return sum / static_cast<double>(idx.size());
}

BodyModel parse_body_model() {
  const auto doc = nlohmann::json::parse(kBodyModelJson);
  BodyModel model;
  std::map<std::string, int> element_index;
  for (const auto& e : doc.at("elements")) {
    element_index[e.at("name").get<std::string>()] = static_cast<int>(model.elements.size());
    model.elements.push_back({e.at("name").get<std::string>(), e.at("mass_percent").get<double>() / 100.0});
  }
  for (const auto& m : doc.at("markers")) {
    BodyMarker marker;
    marker.name = m.at("name").get<std::string>();
    const auto& rest = m.at("rest");
    marker.rest = Eigen::Vector3d(rest[0].get<double>(), rest[1].get<double>(), rest[2].get<double>());
    if (!m.at("element").is_null()) marker.element = element_index.at(m.at("element").get<std::string>());
    model.markers.push_back(marker);
  }
  assert(model.markers.size() == kBodyMarkerCount);
  const std::string center = doc.at("center").at("name").get<std::string>();
  const auto& json_markers = doc.at("markers");
  for (size_t i = 0; i < model.markers.size(); ++i) {
    const std::string parent = json_markers[i].at("parent").get<std::string>();
    model.markers[i].parent = parent == center ? kBodyCenter : model.index_of(parent);
    assert(parent == center || model.markers[i].parent >= 0);
  }
  const auto& frame = doc.at("body_frame");
  model.center_markers = indices_of(model, frame.at("origin"));
  model.frame_up_markers = indices_of(model, frame.at("up_to"));
  model.frame_front_markers = indices_of(model, frame.at("front"));
  model.frame_back_markers = indices_of(model, frame.at("back"));
  for (const auto& [name, names] : doc.at("end_effectors").items())
    model.end_effectors.push_back({name, indices_of(model, names)});

  // Levels: parents may come later in the list, so resolve by walking up.
  for (auto& marker : model.markers) {
    int level = 1;
    for (int p = marker.parent; p != kBodyCenter; p = model.markers[p].parent) {
      ++level;
      assert(level <= kBodyMarkerCount && "cycle in body-model.json");
    }
    marker.level = level;
  }
  const Eigen::Vector3d center_rest = mean_rest(model, model.center_markers);
  for (auto& marker : model.markers) {
    const Eigen::Vector3d parent_rest =
        marker.parent == kBodyCenter ? center_rest : model.markers[marker.parent].rest;
    marker.limb_length = (marker.rest - parent_rest).norm();
  }
  // Mass weights: an element's mass share spread evenly over its markers.
  std::vector<int> markers_per_element(model.elements.size(), 0);
  for (const auto& marker : model.markers)
    if (marker.element >= 0) ++markers_per_element[marker.element];
  for (auto& marker : model.markers)
    if (marker.element >= 0)
      marker.mass_weight = model.elements[marker.element].mass_fraction / markers_per_element[marker.element];
  return model;
}

}  // namespace

int BodyModel::index_of(const std::string& name) const {
  for (size_t i = 0; i < markers.size(); ++i)
    if (markers[i].name == name) return static_cast<int>(i);
  return -1;
}

Eigen::Vector3d BodyModel::rest_center() const {
  return mean_rest(*this, center_markers);
}

const BodyModel& body_model() {
  static const BodyModel model = parse_body_model();
  return model;
}

}  // namespace keypose
