// Issue 8, "the control loop must never fail": Generator<N>::update must not touch the
// heap. Global operator new/delete (every variant) are replaced by counting versions; the
// counting is active only inside a CountedRegion on this thread, so every other test of
// the executable sees the ordinary behaviour (malloc, new_handler, bad_alloc).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include "otgen/otgen.hpp"
#include "otgen/waypoints.hpp"

namespace {

constinit thread_local bool counting = false;
constinit thread_local std::size_t allocations = 0;
constinit thread_local std::size_t deallocations = 0;

void* allocate(std::size_t size, std::size_t alignment) {
  if (counting) ++allocations;
  if (size == 0) size = 1;
  while (true) {
    // aligned_alloc wants a multiple of the alignment.
    void* p = alignment <= __STDCPP_DEFAULT_NEW_ALIGNMENT__
                  ? std::malloc(size)
                  : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    if (p != nullptr) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocate_nothrow(std::size_t size, std::size_t alignment) noexcept {
  try {
    return allocate(size, alignment);
  } catch (...) {
    return nullptr;
  }
}

void deallocate(void* p) noexcept {
  if (p == nullptr) return;
  if (counting) ++deallocations;
  std::free(p);
}

constexpr std::size_t kDefault = __STDCPP_DEFAULT_NEW_ALIGNMENT__;

}  // namespace

// The replaceable global allocation functions ([new.delete]): plain, array, nothrow,
// aligned, and the sized and aligned deallocations.
void* operator new(std::size_t size) { return allocate(size, kDefault); }
void* operator new[](std::size_t size) { return allocate(size, kDefault); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate_nothrow(size, kDefault);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate_nothrow(size, kDefault);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate_nothrow(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate_nothrow(size, static_cast<std::size_t>(alignment));
}
void operator delete(void* p) noexcept { deallocate(p); }
void operator delete[](void* p) noexcept { deallocate(p); }
void operator delete(void* p, std::size_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::size_t) noexcept { deallocate(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete(void* p, std::align_val_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::align_val_t) noexcept { deallocate(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { deallocate(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { deallocate(p); }

namespace {

// Counts this thread's heap calls from construction to stop(). No gtest assertion inside:
// a failing one allocates its message.
class CountedRegion {
 public:
  CountedRegion() {
    allocations = 0;
    deallocations = 0;
    counting = true;
  }
  ~CountedRegion() { counting = false; }
  CountedRegion(const CountedRegion&) = delete;
  CountedRegion& operator=(const CountedRegion&) = delete;
  void stop() { counting = false; }
  std::size_t allocations_seen() const { return allocations; }
  std::size_t deallocations_seen() const { return deallocations; }
};

// Escapes through a volatile store, so that no new-expression below can be elided.
void* volatile sink = nullptr;

struct alignas(64) OverAligned {
  double x[8];
};

// The counting must see every variant; otherwise a zero below would prove nothing.
TEST(HeapAllocations, CountingSeesEveryAllocationVariant) {
  CountedRegion region;
  int* one = new int(1);
  sink = one;
  delete one;
  int* many = new int[5];
  sink = many;
  delete[] many;
  int* maybe = new (std::nothrow) int(2);
  sink = maybe;
  delete maybe;
  int* maybe_many = new (std::nothrow) int[3];
  sink = maybe_many;
  delete[] maybe_many;
  OverAligned* aligned = new OverAligned{};
  sink = aligned;
  delete aligned;
  OverAligned* aligned_many = new OverAligned[2];
  sink = aligned_many;
  delete[] aligned_many;
  void* raw = ::operator new (24, std::align_val_t{128}, std::nothrow);
  sink = raw;
  ::operator delete (raw, std::align_val_t{128}, std::nothrow);
  auto owned = std::make_unique<std::string>(100, 'x');  // through std::allocator
  sink = owned.get();
  owned.reset();
  region.stop();
  EXPECT_EQ(region.allocations_seen(), 9u);
  EXPECT_EQ(region.deallocations_seen(), 9u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(raw) % 128, 0u);
}

TEST(HeapAllocations, NothingIsCountedOutsideARegion) {
  { CountedRegion region; }
  int* p = new int(3);
  sink = p;
  delete p;
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(deallocations, 0u);
}

struct LoopCase {
  otgen::Synchronization sync;
  otgen::Interface interface;
  bool moving_target;  // a non-zero target velocity (and a moving start)
  // false: new_state fed back exactly, so update follows its trajectory (plans once);
  // true: fed back one ulp off (behind the motion), as a measured state, so every update
  // plans anew.
  bool measured;
};

std::string case_name(const LoopCase& c) {
  const char* sync = c.sync == otgen::Synchronization::Time           ? "Time"
                     : c.sync == otgen::Synchronization::Phase        ? "Phase"
                     : c.sync == otgen::Synchronization::StraightLine ? "StraightLine"
                                                                      : "None";
  return std::string(sync) + (c.interface == otgen::Interface::Position ? "Position" : "Velocity") +
         (c.moving_target ? "MovingTarget" : "TargetAtRest") + (c.measured ? "Measured" : "");
}

// Names the case in test listings (instead of the struct's bytes).
void PrintTo(const LoopCase& c, std::ostream* os) { *os << case_name(c); }

struct LoopOutcome {
  std::size_t cycles = 0;
  std::size_t calculations = 0;  // updates that planned anew
  bool finished = false;
  otgen::Result first_error = otgen::Result::Working;
  std::size_t allocations = 0;
  std::size_t deallocations = 0;
};

// Axis k's problem: different displacements and limits per axis, so that synchronization
// has work to do. Position interface: from rest to rest, or from a moving start to a moving
// target. Velocity interface: from a moving start to rest, or from rest to a velocity.
template <std::size_t DOFs>
void fill_input(otgen::InputParameter<DOFs>& input, std::size_t axes, const LoopCase& c) {
  input.synchronization = c.sync;
  for (std::size_t k = 0; k < axes; ++k) {
    const double s = static_cast<double>(k);
    input.interface[k] = c.interface;
    input.limits[k] = {1.0 + 0.1 * s, -0.9 - 0.05 * s, 0.8 + 0.1 * s, -0.9, 2.0 + 0.2 * s};
    if (c.interface == otgen::Interface::Position) {
      const bool moving = c.moving_target;
      input.current[k] = {0.1 * s - 0.3, moving ? 0.2 - 0.1 * s : 0.0, moving ? -0.1 : 0.0};
      input.target[k] = {1.0 + 0.5 * s, moving ? 0.3 - 0.15 * s : 0.0, 0.0};
    } else {
      const bool moving = c.moving_target;
      input.current[k] = {0.0, moving ? 0.0 : 0.4 + 0.1 * s, 0.0};
      input.target[k] = {0.0, moving ? 0.5 - 0.2 * s : 0.0, 0.0};
    }
  }
}

// Closed loop: output.new_state becomes the next cycle's current state until Finished.
template <std::size_t DOFs>
LoopOutcome run_loop(std::size_t axes, const LoopCase& c) {
  constexpr double kCycle = 0.002;
  constexpr std::size_t kMaxCycles = 5000;  // 10 s: beyond these problems' durations (< 4 s)
  // Everything large lives on the heap, allocated before counting starts.
  auto generator = std::make_unique<otgen::Generator<DOFs>>(kCycle);
  std::unique_ptr<otgen::InputParameter<DOFs>> input;
  if constexpr (DOFs == otgen::kDynamicDOFs) {
    input = std::make_unique<otgen::InputParameter<DOFs>>(axes);
  } else {
    input = std::make_unique<otgen::InputParameter<DOFs>>();
  }
  auto output = std::make_unique<otgen::OutputParameter<DOFs>>();
  fill_input(*input, axes, c);

  LoopOutcome outcome;
  CountedRegion region;
  while (outcome.cycles < kMaxCycles) {
    ++outcome.cycles;
    const otgen::Result r = generator->update(*input, *output);
    outcome.calculations += output->new_calculation ? 1 : 0;
    if (otgen::is_error(r)) {
      outcome.first_error = r;
      break;
    }
    if (r == otgen::Result::Finished) {
      outcome.finished = true;
      break;
    }
    for (std::size_t k = 0; k < axes; ++k) {
      input->current[k] = output->new_state[k];
      // One ulp behind the motion: a measurement ahead of a moving target's position would
      // have passed it and need a loop back, which a memoryless loop never finishes.
      otgen::State& s = input->current[k];
      if (c.measured) s.p = std::nextafter(s.p, s.v > 0.0 ? -1e300 : 1e300);
    }
  }
  region.stop();
  outcome.allocations = region.allocations_seen();
  outcome.deallocations = region.deallocations_seen();
  return outcome;
}

std::vector<LoopCase> loop_cases() {
  std::vector<LoopCase> cases;
  for (const otgen::Synchronization sync :
       {otgen::Synchronization::Time, otgen::Synchronization::Phase,
        otgen::Synchronization::StraightLine, otgen::Synchronization::None}) {
    for (const otgen::Interface interface :
         {otgen::Interface::Position, otgen::Interface::Velocity}) {
      for (const bool moving : {false, true}) {
        for (const bool measured : {false, true}) {
          cases.push_back({sync, interface, moving, measured});
        }
      }
    }
  }
  return cases;
}

class ClosedLoopTest : public ::testing::TestWithParam<LoopCase> {};

// Only the heap is this test's subject. A loop that ends in an error or never finishes
// (the runtime's own failures are test_closed_loop.cpp's subject) is still counted over
// every cycle it ran, error path included, and named on stdout so that it is not lost.
void expect_no_heap(const LoopOutcome& outcome, std::size_t axes, bool measured) {
  EXPECT_EQ(outcome.allocations, 0u) << axes << " axes, " << outcome.cycles << " cycles";
  EXPECT_EQ(outcome.deallocations, 0u) << axes << " axes";
  EXPECT_GT(outcome.cycles, 10u) << "a loop that short would prove little";
  const bool failed = outcome.first_error != otgen::Result::Working;
  if (measured && !failed) {
    EXPECT_EQ(outcome.calculations, outcome.cycles) << "every measured state is planned anew";
  }
  if (failed) {
    std::printf("note: %zu axes: the loop stopped at cycle %zu with %s\n", axes, outcome.cycles,
                otgen::result_name(outcome.first_error));
  } else if (!outcome.finished) {
    std::printf("note: %zu axes: not finished after %zu cycles\n", axes, outcome.cycles);
  }
}

TEST_P(ClosedLoopTest, UpdateNeverAllocates) {
  expect_no_heap(run_loop<1>(1, GetParam()), 1, GetParam().measured);
  expect_no_heap(run_loop<3>(3, GetParam()), 3, GetParam().measured);
  expect_no_heap(run_loop<7>(7, GetParam()), 7, GetParam().measured);
  expect_no_heap(run_loop<otgen::kDynamicDOFs>(5, GetParam()), 5, GetParam().measured);
}

INSTANTIATE_TEST_SUITE_P(HeapAllocations, ClosedLoopTest, ::testing::ValuesIn(loop_cases()),
                         [](const auto& info) { return case_name(info.param); });

}  // namespace

// Free target components (the free Step-1 families, their fixing for synchronization): no
// heap either, for every synchronization, over a closed loop planned anew every cycle.
TEST(HeapAllocations, FreeComponentsNeverAllocate) {
  for (const otgen::Synchronization sync :
       {otgen::Synchronization::None, otgen::Synchronization::Time,
        otgen::Synchronization::TimeIfNecessary, otgen::Synchronization::Phase}) {
    auto generator = std::make_unique<otgen::Generator<3>>(0.01);
    auto input = std::make_unique<otgen::InputParameter<3>>();
    auto output = std::make_unique<otgen::OutputParameter<3>>();
    input->synchronization = sync;
    input->limits.fill({1.0, -1.0, 0.5, -0.5, 1.0});
    input->current = {otgen::State{0, 0.2, 0}, {0, 0, 0.1}, {1, -0.1, 0}};
    input->target = {otgen::State{2, 0, 0}, {-1, 0.3, 0}, {0.5, 0.2, 0}};
    input->free[0] = {true, true};
    input->free[1] = {false, true};
    input->interface[2] = otgen::Interface::Velocity;
    input->free[2] = {false, true};
    input->minimum_duration = 1.0;
    std::size_t cycles = 0, errors = 0;
    CountedRegion region;
    for (; cycles < 2000; ++cycles) {
      const otgen::Result r = generator->update(*input, *output);
      if (otgen::is_error(r)) ++errors;
      if (r != otgen::Result::Working) break;
      for (std::size_t k = 0; k < 3; ++k) {
        input->current[k] = output->new_state[k];
        input->current[k].p = std::nextafter(input->current[k].p, -1e9);  // plans anew
      }
    }
    region.stop();
    EXPECT_EQ(region.allocations_seen(), 0u) << otgen::synchronization_name(sync);
    EXPECT_EQ(errors, 0u) << otgen::synchronization_name(sync);
    EXPECT_GT(cycles, 10u) << otgen::synchronization_name(sync);
  }
}

// Moving targets (the target frame, the absolute-frame search of an accelerating target) and
// waypoint chains: no heap, in a loop that re-predicts the target every cycle.
TEST(HeapAllocations, MovingTargetsAndWaypointsNeverAllocate) {
  for (const otgen::Synchronization sync :
       {otgen::Synchronization::None, otgen::Synchronization::Time,
        otgen::Synchronization::Phase}) {
    auto generator = std::make_unique<otgen::Generator<3>>(0.01);
    auto input = std::make_unique<otgen::InputParameter<3>>();
    auto output = std::make_unique<otgen::OutputParameter<3>>();
    auto chain = std::make_unique<otgen::WaypointTrajectory<3, 3>>();
    auto scratch = std::make_unique<otgen::InputParameter<3>>();
    auto leg = std::make_unique<otgen::Trajectory<3>>();
    std::array<otgen::Waypoint<3>, 2> waypoints{};
    input->synchronization = sync;
    input->limits.fill({1.0, -1.0, 0.5, -0.5, 1.0});
    input->current = {otgen::State{0, 0.2, 0}, {0, 0, 0.1}, {1, -0.1, 0}};
    input->target = {otgen::State{2, 0.3, 0}, {-1, -0.2, 0.02}, {0.5, 0.1, -0.01}};
    input->target_motion.fill(otgen::TargetMotion::Moving);
    waypoints[0].state = {otgen::State{1, 0.5, 0}, {0, 0, 0}, {2, 0, 0}};
    waypoints[0].free[0].velocity = true;
    waypoints[1].state = {otgen::State{3, 0.2, 0}, {1, 0, 0}, {0, -0.2, 0}};
    waypoints[1].motion[1] = otgen::TargetMotion::Moving;
    std::size_t cycles = 0, errors = 0;
    CountedRegion region;
    if (otgen::is_error(
            otgen::calculate_waypoints(*generator, *input, waypoints, *chain, *scratch, *leg))) {
      ++errors;
    }
    for (; cycles < 2000; ++cycles) {
      const otgen::Result r = generator->update(*input, *output);
      if (otgen::is_error(r)) ++errors;
      if (r != otgen::Result::Working) break;
      output->pass_to_input(*input);
      for (std::size_t k = 0; k < 3; ++k) {
        input->target[k] = otgen::target_state_at(input->target[k], 0.01);  // plans anew
      }
    }
    region.stop();
    EXPECT_EQ(region.allocations_seen(), 0u) << otgen::synchronization_name(sync);
    EXPECT_EQ(errors, 0u) << otgen::synchronization_name(sync);
    EXPECT_GT(cycles, 10u) << otgen::synchronization_name(sync);
  }
}
