// Marker sets of numbered clusters, one rigid cluster per body segment (OptiTrack Arena/Motive skeletons
// `Skeleton_Hip1…4`, `Skeleton_LThigh1…2`; gait-lab cluster sets `PV1…4`, `LTH1…4`, `LSK1…4`, `LFT1…3`),
// turned into the body model's landmarks so that map_markers_to_body can read them.
//
// A label is a cluster marker when its base name (marker_base_name) is an optional side (L, R, LEFT, RIGHT),
// a segment word and a number: pelvis HIP/HIPS/PV/PELVIS/WAIST, thorax CHEST/TORSO/TRUNK/THORAX/BACK, head
// HEAD, shoulder SHOULDER/SHO, upper arm UARM/UPPERARM/UA, forearm FARM/FOREARM/FA, hand HAND, thigh
// THIGH/TH, shank SHIN/SHANK/SK, foot FOOT/FT. A cluster's centre is the mean of its markers (valid in a
// frame when all of them are): the markers are on one segment, so their mean moves with it.
//
// Per frame, in the pelvis frame (x from the pelvis cluster's left markers to its right ones, sides read
// along the limbs' left→right axis; z from the pelvis centre P towards the thorax, else the head, else away
// from the legs; y = z × x forwards):
//   LFWT, RFWT, LBWT, RBWT   P + R·(rest − rest waist centre)
//   C7, CLAV, STRN, T10      around the thorax centre moved onto the pelvis's mid-plane (T'), in the trunk
//                            frame (z from P to T', x across the shoulder clusters), by their rest offsets
//   LFHD … RBHD              around the head centre, z from T' to it, by their rest offsets
//   LSHO                     the shoulder cluster's centre
//   LELB                     midway between upper-arm and forearm centres; without a forearm cluster 1/4 of
//                            the way from the upper-arm centre to the hand's
//   LWRA = LWRB              midway between forearm and hand centres, else the hand's centre
//   LFIN                     0.08 m beyond the wrist, along elbow → wrist
//   LTHI                     the left thigh cluster's centre
//   LSHO (no shoulder cluster) on the thorax cluster, by its rest offset in the trunk frame
//   LKNE                     midway between thigh and shank centres; without a shank cluster 0.34 of the
//                            way from the thigh centre to the foot's
//   LANK                     3/4 of the way from the shank centre to the foot's
//   LHEE, LTOE, LMT5 (and LANK without a shank cluster)  on a foot cluster of two or more markers, by
//                            their rest offsets in the foot's frame where it stands under the pelvis, carried
//                            rigidly with the cluster (two markers: about their axis the foot turns with the
//                            pelvis's up)
// and the same for R. Whatever the set has no cluster for is left to map_markers_to_body (placed from the
// body model, said there).
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct ClusterLandmarks {
  Take take;                         // labels: body-model names; positions #frames by 3·#landmarks, Z up
  std::vector<std::string> sources;  // per landmark: the clusters it comes from, for the mapping report
  std::string set;                   // "OptiTrack Skeleton clusters" or "segment marker clusters"
  std::string note;                  // one sentence saying how the landmarks were placed
};

// take: a marker take (#frames by 3·#markers). Errors: kUnsupportedFormat when the labels are not a cluster
// set (fewer than four cluster markers, or no left/right pair of limb clusters); kNotEnoughData naming what
// is missing when they are but no pelvis cluster is among them.
Result<ClusterLandmarks> landmarks_from_marker_clusters(const Take& take);

}  // namespace keypose
