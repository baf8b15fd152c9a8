#include "core/keypose/extract_keyposes.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/keypose/merge_still_keyposes.h"

namespace keypose {

const char* keypose_source_name(KeyposeSource source) {
  switch (source) {
    case KeyposeSource::kGlobal:
      return "global";
    case KeyposeSource::kLocal:
      return "local";
    case KeyposeSource::kSpeed:
      return "speed";
    case KeyposeSource::kOptimal:
      return "optimal";
  }
  return "unknown";
}

const char* keypose_method_name(KeyposeMethod method) {
  return method == KeyposeMethod::kOptimal ? "optimal" : "energy";
}

std::vector<Keypose> select_keyposes(const std::vector<Candidate>& global,
                                     const std::vector<Candidate>& local, double fps) {
  std::map<int, const Candidate*> global_by_beat, local_by_beat;
  for (const Candidate& c : global) global_by_beat.emplace(c.beat, &c);
  for (const Candidate& c : local) local_by_beat.emplace(c.beat, &c);
  std::set<int> beats;
  for (const auto& [beat, c] : global_by_beat) beats.insert(beat);
  for (const auto& [beat, c] : local_by_beat) beats.insert(beat);
  std::set<int> taken;
  for (const auto& [beat, c] : global_by_beat) taken.insert(c->frame);

  std::vector<Keypose> out;
  for (int beat : beats) {
    if (auto g = global_by_beat.find(beat); g != global_by_beat.end()) {
      out.push_back({g->second->frame, g->second->frame / fps, beat, KeyposeSource::kGlobal});
    } else {
      const Candidate* c = local_by_beat.at(beat);
      if (!taken.insert(c->frame).second) continue;
      out.push_back({c->frame, c->frame / fps, beat, KeyposeSource::kLocal});
    }
  }
  return out;
}

Result<KeyposeExtraction> extract_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                           const KeyposeOptions& options) {
  auto energy = compute_energy(motion, options.energy);
  if (!energy) return energy.error();
  KeyposeExtraction out;
  out.energy = std::move(*energy);
  auto global = find_candidates(out.energy.global, out.energy.fps, beats.times_s, options.global);
  if (!global) return global.error();
  auto local = find_candidates(out.energy.local, out.energy.fps, beats.times_s, options.local);
  if (!local) return local.error();
  out.global_unit = energy_unit(out.energy.global, options.global);
  out.local_unit = energy_unit(out.energy.local, options.local);
  out.global_candidates = std::move(*global);
  out.local_candidates = std::move(*local);
  out.keyposes = merge_still_keyposes(
      motion.positions, select_keyposes(out.global_candidates, out.local_candidates, out.energy.fps),
      options.still_m);
  out.energy_keypose_count = static_cast<int>(out.keyposes.size());
  if (options.method == KeyposeMethod::kEnergy) return out;

  OptimalKeyposeOptions optimal = options.optimal;
  optimal.distance_s = options.global.distance_s;  // one Diff_Dt for both methods (the app's slider)
  if (optimal.count == 0 && optimal.budget_mm == 0) optimal.count = std::max(1, out.energy_keypose_count);
  for (const auto* candidates : {&out.global_candidates, &out.local_candidates})
    for (const Candidate& c : *candidates) optimal.candidate_frames.push_back(c.frame);
  auto selected = optimal_keyposes(motion, beats, optimal);
  if (!selected) return selected.error();
  out.method = KeyposeMethod::kOptimal;
  out.optimal_rms_mm = selected->rms_mm;
  out.keyposes.clear();
  for (size_t i = 0; i < selected->frames.size(); ++i)
    out.keyposes.push_back({selected->frames[i], selected->frames[i] / out.energy.fps, selected->beats[i],
                            KeyposeSource::kOptimal});
  return out;
}

}  // namespace keypose
