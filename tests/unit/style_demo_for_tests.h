// The built-in demo as style takes for the style tests and the benchmark: every performer's prepared motion
// with its ground-truth keyposes, named "P1", "P2", …
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/style/style_recognition_types.h"
#include "core/synth/synthesize_dance.h"

namespace keypose::testing {

inline std::string demo_person(int performer) {
  return "P" + std::to_string(performer + 1);
}

inline std::vector<StyleTake> demo_style_takes(const SynthOptions& synth = {}) {
  SynthOptions o = synth;
  o.music = false;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  std::vector<StyleTake> out;
  if (!dance) return out;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    EXPECT_TRUE(motion.ok());
    if (!motion) continue;
    out.push_back({motion->positions.cast<double>(), dance->truth.performers[p].keypose_frames,
                   demo_person(static_cast<int>(p))});
  }
  return out;
}

}  // namespace keypose::testing
