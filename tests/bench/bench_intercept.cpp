// Interception against the fixed target of the same family (Google Benchmark):
//   BM_Intercept/<set>/<target>  Generator::calculate over the problems of a reference set,
//                                the target state (p, v) of each problem taken as
//                                  fixed:        a fixed target passed with velocity v;
//                                  moving:       a target moving at constant velocity v;
//                                  accelerating: moving at v with a tenth of the acceleration
//                                                limit toward zero velocity
//                                (target acceleration 0 otherwise; the problems each target
//                                kind cannot meet are left out, `problems` counts the rest).
// Counter us_per_problem: mean wall time of one calculation, the set back to back.
// Run: otgen_bench_intercept [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_sets.hpp"
#include "otgen/otgen.hpp"

namespace {

using otgen::bench::SetProblem;
using Input = otgen::InputParameter<otgen::kDynamicDOFs>;

enum class TargetKind { Fixed, Moving, Accelerating };

const char* kind_name(TargetKind k) {
  return k == TargetKind::Fixed ? "fixed" : k == TargetKind::Moving ? "moving" : "accelerating";
}

struct Inputs {
  std::vector<std::unique_ptr<Input>> inputs;
};

Inputs make_inputs(const std::string& set, TargetKind kind) {
  Inputs out;
  auto generator = std::make_unique<otgen::Generator<otgen::kDynamicDOFs>>(0.001);
  auto trajectory = std::make_unique<otgen::Trajectory<otgen::kDynamicDOFs>>();
  for (const SetProblem& p : otgen::bench::load_set(set)) {
    auto in = std::make_unique<Input>(p.axes.size());
    in->synchronization = p.sync == otgen::bench::SetSync::None ? otgen::Synchronization::None
                                                                : otgen::Synchronization::Time;
    for (std::size_t k = 0; k < p.axes.size(); ++k) {
      const otgen::AxisProblem& a = p.axes[k];
      in->current[k] = a.start;
      in->target[k] = {a.target.p, a.target.v, 0.0};
      in->limits[k] = a.limits;
      if (kind != TargetKind::Fixed) in->target_motion[k] = otgen::TargetMotion::Moving;
      if (kind == TargetKind::Accelerating) {
        in->target[k].a = 0.1 * (a.target.v > 0 ? a.limits.amin : a.limits.amax);
      }
    }
    if (!otgen::is_error(generator->calculate(*in, *trajectory))) {
      out.inputs.push_back(std::move(in));
    }
  }
  return out;
}

void bm_intercept(benchmark::State& state, const std::string& set, TargetKind kind) {
  const Inputs inputs = make_inputs(set, kind);
  auto generator = std::make_unique<otgen::Generator<otgen::kDynamicDOFs>>(0.001);
  auto trajectory = std::make_unique<otgen::Trajectory<otgen::kDynamicDOFs>>();
  using Clock = std::chrono::steady_clock;
  double seconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point begin = Clock::now();
    for (const auto& in : inputs.inputs) {
      benchmark::DoNotOptimize(generator->calculate(*in, *trajectory));
    }
    seconds += std::chrono::duration<double>(Clock::now() - begin).count();
  }
  const double n = static_cast<double>(inputs.inputs.size() * state.iterations());
  state.counters["us_per_problem"] = n > 0 ? 1e6 * seconds / n : 0.0;
  state.counters["problems"] = static_cast<double>(inputs.inputs.size());
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* set : {"pos1_inside", "pos3_time"}) {
    for (TargetKind kind : {TargetKind::Fixed, TargetKind::Moving, TargetKind::Accelerating}) {
      const std::string name = std::string("BM_Intercept/") + set + "/" + kind_name(kind);
      benchmark::RegisterBenchmark(name.c_str(), bm_intercept, std::string(set), kind)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
