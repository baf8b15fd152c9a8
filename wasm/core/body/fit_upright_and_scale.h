// Stands a mapped take upright and at human size from the body's own proportions, not from a unit guess.
//
// Upright: the trunk's direction (waist centre → mean of C7 and CLAV), median over up to 500 frames spread
// over the take, snapped to the nearest axis; when that axis is not +Z the take is turned by the proper
// rotation taking it to +Z (a Z-up BVH read as Y-up, a Y-up file read as Z-up), so left and right are kept.
// Size: s = median over those frames of the summed lengths of the shanks (ANK–KNE), thighs (KNE–FWT) and
// trunk (waist centre–C7) that the file holds (found markers), divided by the same sum in the body model's
// rest pose; the standing height is s × 1.75 m (the rest pose's forehead markers at 1.66 m plus 9 cm to the
// crown). When it lies outside 1.0–2.2 m and the unit was guessed (skeleton formats; C3D and TRC state
// theirs), the take is rescaled by the ratio of two of the readers' units or decimetres (MakeHuman's: m, dm,
// cm, mm, in, in/0.45) that brings it nearest 1.7 m, else (no unit fits) straight to 1.7 m. scale_override >
// 0 applies that factor instead. Told in motion.mapping (height_m, scale, scale_basis, turned_upright) and in
// warnings.
#pragma once

#include <string>

#include "core/types.h"

namespace keypose {

// motion: #frames by 3·33 (positions changed in place); source_unit: the reader's unit name; unit_stated:
// the file says its unit.
void fit_upright_and_scale(BodyMotion& motion, const std::string& source_unit, bool unit_stated,
                           double scale_override = 0);

}  // namespace keypose
