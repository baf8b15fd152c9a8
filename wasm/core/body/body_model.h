// The 33-marker body model of the method, parsed once from shared/body-model.json (embedded at build time).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace keypose {

constexpr int kBodyMarkerCount = 33;
constexpr int kBodyCenter = -1;  // parent index of the level-1 markers: the waist centre

struct BodyElement {
  std::string name;
  double mass_fraction = 0;  // share of the whole body's mass (Table 2.1 / 100)
};

struct BodyMarker {
  std::string name;
  int parent = kBodyCenter;                        // index into BodyModel::markers, or kBodyCenter
  int level = 1;                                   // number of links from the waist centre (level 0)
  int element = -1;                                // index into BodyModel::elements, -1 for none
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();  // rest pose, metres, floor origin below the waist centre
  double mass_weight = 0;                          // Table 2.2 (as read, see shared/body-model.json)
  double limb_length = 0;                          // metres: distance to the parent in the rest pose
};

struct EndEffector {
  std::string name;          // left_hand, right_hand, left_foot, right_foot
  std::vector<int> markers;  // its position is the mean of these
};

struct BodyModel {
  std::vector<BodyMarker> markers;  // kBodyMarkerCount, in the method's order
  std::vector<BodyElement> elements;
  std::vector<EndEffector> end_effectors;
  std::vector<int> center_markers;       // the waist markers whose mean is the body centre
  std::vector<int> frame_up_markers;     // Z points from the centre to the mean of these
  std::vector<int> frame_front_markers;  // Y points from the mean of the back markers to these
  std::vector<int> frame_back_markers;

  // -1 when the name is not a body marker.
  int index_of(const std::string& name) const;
  Eigen::Vector3d rest_center() const;
};

// The model, parsed on first use; the embedded JSON is validated by the unit tests.
const BodyModel& body_model();

}  // namespace keypose
