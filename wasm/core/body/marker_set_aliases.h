// Marker names of the common marker sets, read as the body model's (Vicon) names.
//
//   Plug-in Gait     LASI/RASI → LFWT/RFWT, LPSI/RPSI → LBWT/RBWT (SACR: see map_markers_to_body), the
//                    rest (LFHD…, C7, T10, CLAV, STRN, LSHO, LELB, LWRA, LWRB, LFIN, LTHI, LKNE, LANK, LHEE,
//                    LTOE) as in the body model
//   ISB / CAST       L_IAS/L_IPS → LFWT/LBWT, CV7 → C7, TV10 → T10, SJN → CLAV, SXS → STRN, L_SAE → LSHO,
//                    L_HLE → LELB, L_RSP/L_USP (or L_UHE) → LWRA/LWRB, L_HM2 → LFIN, L_FLE → LKNE, L_FAL →
//                    LANK, L_FCC → LHEE, L_FM2 → LTOE, L_FM5 → LMT5, L_HF?/GLAB... (head) → LFHD/RFHD
//   OptiTrack        WaistLFront/WaistRFront/WaistLBack/WaistRBack, BackTop → C7, Chest → CLAV, LShoulderTop
//   →
//                    LSHO, LElbowOut → LELB, LWristIn/LWristOut → LWRA/LWRB, LHandOut → LFIN, LThigh → LTHI,
//                    LKneeOut → LKNE, LAnkleOut → LANK, LHeel → LHEE, LToeIn → LTOE, LToeOut → LMT5
//   OptiTrack Biomech (57)  LIAS/LIPS → LFWT/LBWT, LCAJ → LSHO, LHLE → LELB, LRSP/LUSP → LWRA/LWRB, LHM2
//                    → LFIN, LFLE → LKNE, LFAL → LANK, LFCC → LHEE, LFM2 → LTOE, LFM5 → LMT5, LAH/LPH →
//                    LFHD/LBHD (CV7, SJN, SXS as ISB)
// and the same for R; Motive's Conventional sets use the Plug-in Gait names. Numbered segment clusters
// (`Skeleton_LThigh1…`) are read by landmarks_from_marker_clusters.h. Names are compared upper case after any
// "subject:" prefix and OptiTrack's "Skeleton…_" prefix.
#pragma once

#include <string>

namespace keypose {

// The upper-case name without subject prefix ("Matt:LASI" → "LASI", "Skeleton_WaistLFront" → "WAISTLFRONT").
std::string marker_base_name(const std::string& label);

// The body-model marker name a base name stands for in one of the sets above ("LASI" → "LFWT"), the name
// itself when it is a body-model name, or "" when it is neither. set, when given, receives the set's name
// ("Plug-in Gait", "ISB/CAST", "OptiTrack", "OptiTrack Biomech", or "" for body-model names).
std::string body_marker_alias(const std::string& base_name, std::string* set = nullptr);

}  // namespace keypose
