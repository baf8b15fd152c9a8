// A first guess of which body marker each unlabelled marker is (Channel1…N), from where the markers are on
// the body: in frames where the markers are seen, the take is stood on the floor, scaled to the rest pose's
// height and turned about the vertical (Z up) until an optimal one-to-one assignment (assign_by_least_cost)
// of the observed markers to the 33 body markers' rest positions (shared/body-model.json) costs least; the
// frames' assignments then vote for one labelling. Toes ahead of heels, the head's and chest's front markers
// ahead of the back ones: the rest pose's front/back and left/right come with the turn (a turn never
// mirrors). Frames: up to 60 where the most markers are seen; the third whose fits cost least (nearest the
// rest pose) vote. The arms, which a dance moves most, are matched after the trunk, head and legs by their
// reach from the shoulders. A file that does not say which axis is up stands along its markers' largest
// extent.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

// A body marker at least this share of the voting frames agree on is "agreed"; a guess with fewer than
// kGeometricTrusted agreed body markers (of 33) is too unsure to open a take by. Measured on stripped real
// files (tests/accuracy/test_label_markers_real.cpp): the agreed markers are right about 9 times in 10, the
// trusted files' markers 87 %.
constexpr double kGeometricAgreed = 0.6;
constexpr int kGeometricTrusted = 28;
// A guessed marker's confidence as shown is its agreement times this: below the app's "unsure" line, so the
// mapping dialog opens to confirm it.
constexpr double kGeometricGuessShown = 0.75;

struct GeometricLabels {
  std::vector<int> marker;         // kBodyMarkerCount: the take's marker index for each body marker, or -1
  std::vector<double> confidence;  // kBodyMarkerCount: share of the voting frames that agree (0..1)
  int frames_used = 0;             // how many frames voted
  int agreed = 0;                  // body markers with confidence >= kGeometricAgreed
};

// take: #frames by 3·#markers, metres, Z up, with at least 20 markers. A body marker that fewer than a third
// of the frames agree on is left unassigned (-1). Fails with kNotEnoughData when too few markers or no frame
// where most of them are seen.
Result<GeometricLabels> label_markers_by_geometry(const Take& take);

// The guess as the user's assignments would be given: body marker name → the take's label.
std::vector<std::pair<std::string, std::string>> geometric_label_parts(const GeometricLabels& labels,
                                                                       const Take& take);

}  // namespace keypose
