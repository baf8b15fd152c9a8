// The built-in demo as style samples for the style tests and the benchmark: every performer's every segment
// (ground-truth keyposes) normalised and resampled, labelled with its performer, task and cycle.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/style/style_types.h"
#include "core/style/style_vector.h"
#include "core/synth/synthesize_dance.h"

namespace keypose::testing {

struct DemoSample {
  StyleSample sample;
  int performer = 0;
  int task = 0;
  int cycle = 0;
};

inline std::vector<DemoSample> demo_style_samples(const SynthOptions& synth = {},
                                                  const StyleVectorOptions& vector_options = {}) {
  SynthOptions o = synth;
  o.music = false;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  std::vector<DemoSample> out;
  if (!dance) return out;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    EXPECT_TRUE(motion.ok());
    if (!motion) continue;
    for (const SynthSegment& s : dance->truth.performers[p].segments) {
      auto v = style_vector(motion->positions, s.start_frame, s.end_frame, vector_options);
      EXPECT_TRUE(v.ok());
      if (!v) continue;
      out.push_back(
          {{std::move(v).value(), "P" + std::to_string(s.performer + 1), "T" + std::to_string(s.task + 1)},
           s.performer,
           s.task,
           s.cycle});
    }
  }
  return out;
}

}  // namespace keypose::testing
