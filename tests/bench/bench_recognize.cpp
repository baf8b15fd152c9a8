// One recognition of one probe against the demo's training tensor (8 performers × 8 tasks, cycle 1):
// known task, known person, and alien (with its trained values) — the method needed 40-70 s per probe.
#include <benchmark/benchmark.h>

#include "core/style/build_tensor_model.h"
#include "core/style/recognize_alien.h"
#include "core/style/recognize_known.h"
#include "core/style/trained_variation.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

struct DemoModel {
  TensorModel model;
  std::vector<double> trained_people;
  Eigen::VectorXd probe;
};

const DemoModel& demo_model() {
  static const DemoModel kModel = [] {
    const auto samples = testing::demo_style_samples();
    std::vector<StyleSample> train, validation;
    DemoModel out;
    for (const auto& d : samples) {
      if (d.cycle == 0) train.push_back(d.sample);
      if (d.cycle == 1) validation.push_back(d.sample);
      if (d.cycle == 2 && d.performer == 3 && d.task == 5) out.probe = d.sample.vector;
    }
    out.model = std::move(build_tensor_model(train)).value();
    out.trained_people = std::move(trained_variation(out.model, kPeopleMode, validation)).value();
    return out;
  }();
  return kModel;
}

void BM_RecognizeKnownTask(benchmark::State& state) {
  const DemoModel& d = demo_model();
  for (auto _ : state) benchmark::DoNotOptimize(recognize_known(d.model, kTaskMode, d.probe));
}
BENCHMARK(BM_RecognizeKnownTask)->Unit(benchmark::kMillisecond);

void BM_RecognizeKnownPerson(benchmark::State& state) {
  const DemoModel& d = demo_model();
  for (auto _ : state) benchmark::DoNotOptimize(recognize_known(d.model, kPeopleMode, d.probe));
}
BENCHMARK(BM_RecognizeKnownPerson)->Unit(benchmark::kMillisecond);

void BM_RecognizeAlienPerson(benchmark::State& state) {
  const DemoModel& d = demo_model();
  for (auto _ : state)
    benchmark::DoNotOptimize(recognize_alien(d.model, kPeopleMode, d.probe, d.trained_people));
}
BENCHMARK(BM_RecognizeAlienPerson)->Unit(benchmark::kMillisecond);

void BM_BuildDemoTensorModel(benchmark::State& state) {
  const auto samples = testing::demo_style_samples();
  std::vector<StyleSample> train;
  for (const auto& d : samples)
    if (d.cycle == 0) train.push_back(d.sample);
  for (auto _ : state) benchmark::DoNotOptimize(build_tensor_model(train));
}
BENCHMARK(BM_BuildDemoTensorModel)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keypose

BENCHMARK_MAIN();
