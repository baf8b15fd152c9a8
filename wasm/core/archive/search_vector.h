// What a pose search compares (nearest_poses.h), of two kinds, both made from the archive's stored pose
// descriptor (pose_descriptor.h), so an archive needs no second index for either:
// - positions: the descriptor itself, 32 markers × (x, y, z) in body heights;
// - relational: geometric relations between body parts after Müller, Röder and Clausen (2005, "Efficient
//   content-based retrieval of motion capture data"), real-valued rather than thresholded to booleans: how
//   far a hand is above the head or in front of the chest, a foot in front of the other, how bent a knee or
//   an elbow is, distances between joints, all in body heights or (angles) in half turns. Relations do not
//   see where a limb is in absolute terms, only how parts stand to each other, which is what a figure keeps
//   from one dancer to the next.
// Each value belongs to the upper or the lower body (the region a search can be limited to); the mirror
// image of a pose's search vector is the search vector of its mirrored descriptor.
#pragma once

#include <string>
#include <vector>

#include "core/archive/nearest_poses.h"
#include "core/archive/pose_descriptor.h"
#include "core/result.h"

namespace keypose {

enum class SearchVectorKind { kPositions, kRelational };

// "positions" | "relational"; the parser gives kInvalidArgument naming the allowed names.
const char* search_vector_kind_name(SearchVectorKind kind);
Result<SearchVectorKind> parse_search_vector_kind(const std::string& name);

// Values per pose (positions: 96; relational: the relations, padded with zeros to a multiple of 4).
int search_vector_size(SearchVectorKind kind);

// The pose's search vector (search_vector_size(kind) floats).
std::vector<float> search_vector(SearchVectorKind kind, const PoseDescriptor& descriptor);
// Appends it to a block of vectors (a search's candidates, row after row).
void append_search_vector(SearchVectorKind kind, const PoseDescriptor& descriptor, std::vector<float>& block);

// Each value's weight for a search limited to the region: 1 inside, 0 outside (and 0 for padding).
std::vector<float> search_vector_weights(SearchVectorKind kind, PoseRegion region);

}  // namespace keypose
