// The Python module `otgen`: a thin pybind11 layer over the multi-axis API of
// otgen/otgen.hpp with the axis count chosen at run time (Generator<kDynamicDOFs>). Per-axis
// values cross as Python lists (of State, Limits, bool, Interface), sampled trajectories as
// NumPy arrays; an error result raises otgen.Error, whose `result` holds the code.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // lists, and std::optional as None

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "otgen/otgen.hpp"

namespace py = pybind11;

namespace {

constexpr std::size_t kDyn = otgen::kDynamicDOFs;
using Input = otgen::InputParameter<kDyn>;
using Trajectory = otgen::Trajectory<kDyn>;
using Output = otgen::OutputParameter<kDyn>;
using Generator = otgen::Generator<kDyn>;

// otgen.Error (a RuntimeError), created at import; a new reference kept for the module's life.
PyObject* error_type = nullptr;

// Success results pass through, errors raise otgen.Error with the code as `result`.
otgen::Result checked(otgen::Result r) {
  if (!otgen::is_error(r)) return r;
  py::object error = py::reinterpret_borrow<py::object>(error_type)(std::string("otgen: ") +
                                                                    otgen::result_name(r));
  error.attr("result") = py::cast(r);
  PyErr_SetObject(error_type, error.ptr());
  throw py::error_already_set();
}

// The axes' values of one field as a list, and a list (one value per axis) into the field;
// a wrong length is the caller's error, not a silent truncation.
template <typename T>
std::vector<T> axes(const std::array<T, Input::kCapacity>& field, std::size_t n) {
  return std::vector<T>(field.begin(), field.begin() + static_cast<std::ptrdiff_t>(n));
}

template <typename T>
void set_axes(std::array<T, Input::kCapacity>& field, std::size_t n, const std::vector<T>& v,
              const char* name) {
  if (v.size() != n) {
    throw py::value_error(std::string(name) + ": " + std::to_string(v.size()) + " values for " +
                          std::to_string(n) + " axes");
  }
  std::copy(v.begin(), v.end(), field.begin());
}

// A state from a State or any (p, v, a) sequence, so that lists of tuples work as input.
otgen::State to_state(py::handle h) {
  if (py::isinstance<otgen::State>(h)) return h.cast<otgen::State>();
  const auto values = h.cast<std::vector<double>>();
  if (values.size() != 3) throw py::value_error("a state is (p, v, a)");
  return {values[0], values[1], values[2]};
}

std::vector<otgen::State> to_states(const py::sequence& seq) {
  std::vector<otgen::State> states;
  for (py::handle h : seq) states.push_back(to_state(h));
  return states;
}

// Samples every axis at each of `times`: arrays p, v, a, j of shape (len(times), axes).
py::tuple sample(const Trajectory& trajectory,
                 const py::array_t<double, py::array::c_style | py::array::forcecast>& times) {
  if (times.ndim() != 1) throw py::value_error("times: a one-dimensional array");
  const auto n = static_cast<py::ssize_t>(trajectory.size());
  const py::ssize_t m = times.shape(0);
  const std::vector<py::ssize_t> shape{m, n};
  py::array_t<double> p(shape), v(shape), a(shape), j(shape);
  auto t = times.unchecked<1>();
  auto pp = p.mutable_unchecked<2>(), vv = v.mutable_unchecked<2>(), aa = a.mutable_unchecked<2>(),
       jj = j.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < m; ++i) {
    for (py::ssize_t k = 0; k < n; ++k) {
      double jerk = 0.0;
      const otgen::State s = trajectory.profile(static_cast<std::size_t>(k)).at_time(t(i), &jerk);
      pp(i, k) = s.p;
      vv(i, k) = s.v;
      aa(i, k) = s.a;
      jj(i, k) = jerk;
    }
  }
  return py::make_tuple(p, v, a, j);
}

std::string repr(double x) { return py::repr(py::float_(x)).cast<std::string>(); }

std::string state_repr(const otgen::State& s) {
  return "State(p=" + repr(s.p) + ", v=" + repr(s.v) + ", a=" + repr(s.a) + ")";
}

std::string limits_repr(const otgen::Limits& l) {
  return "Limits(vmax=" + repr(l.vmax) + ", vmin=" + repr(l.vmin) + ", amax=" + repr(l.amax) +
         ", amin=" + repr(l.amin) + ", jmax=" + repr(l.jmax) + ")";
}

void bind_enums(py::module_& m) {
  py::enum_<otgen::Result>(m, "Result", "Result of calculate and update (errors raise)")
      .value("Working", otgen::Result::Working)
      .value("Finished", otgen::Result::Finished)
      .value("ErrorInvalidInput", otgen::Result::ErrorInvalidInput)
      .value("ErrorNonFiniteInput", otgen::Result::ErrorNonFiniteInput)
      .value("ErrorMissingLimit", otgen::Result::ErrorMissingLimit)
      .value("ErrorVelocityLimit", otgen::Result::ErrorVelocityLimit)
      .value("ErrorAccelerationLimit", otgen::Result::ErrorAccelerationLimit)
      .value("ErrorJerkLimit", otgen::Result::ErrorJerkLimit)
      .value("ErrorUnreachableTarget", otgen::Result::ErrorUnreachableTarget)
      .value("ErrorOutOfRange", otgen::Result::ErrorOutOfRange)
      .value("ErrorNoProfile", otgen::Result::ErrorNoProfile)
      .value("ErrorSynchronization", otgen::Result::ErrorSynchronization)
      .value("ErrorUnsupported", otgen::Result::ErrorUnsupported)
      .value("ErrorTargetBeyondLimits", otgen::Result::ErrorTargetBeyondLimits)
      .value("ErrorTargetNotInterceptable", otgen::Result::ErrorTargetNotInterceptable);
  py::enum_<otgen::TargetMotion>(m, "TargetMotion")
      .value("Fixed", otgen::TargetMotion::Fixed)
      .value("Moving", otgen::TargetMotion::Moving);
  py::enum_<otgen::Interface>(m, "Interface")
      .value("Position", otgen::Interface::Position)
      .value("Velocity", otgen::Interface::Velocity);
  // What is requested and what a trajectory got (synchronization_applied): one enum.
  py::enum_<otgen::Synchronization>(m, "Synchronization")
      .value("None_", otgen::Synchronization::None)
      .value("Time", otgen::Synchronization::Time)
      .value("TimeIfNecessary", otgen::Synchronization::TimeIfNecessary)
      .value("Phase", otgen::Synchronization::Phase)
      .value("StraightLine", otgen::Synchronization::StraightLine);
  py::enum_<otgen::DurationDiscretization>(m, "DurationDiscretization")
      .value("Continuous", otgen::DurationDiscretization::Continuous)
      .value("Discrete", otgen::DurationDiscretization::Discrete);
  py::enum_<otgen::PhaseFallback>(m, "PhaseFallback")
      .value("None_", otgen::PhaseFallback::None)
      .value("Collinearity", otgen::PhaseFallback::Collinearity)
      .value("ScaledLimits", otgen::PhaseFallback::ScaledLimits)
      .value("Duration", otgen::PhaseFallback::Duration)
      .value("Unsupported", otgen::PhaseFallback::Unsupported);
}

void bind_values(py::module_& m) {
  py::class_<otgen::State>(m, "State", "Kinematic state of one axis")
      .def(py::init([](double p, double v, double a) {
             return otgen::State{p, v, a};
           }),
           py::arg("p") = 0.0, py::arg("v") = 0.0, py::arg("a") = 0.0)
      .def_readwrite("p", &otgen::State::p)
      .def_readwrite("v", &otgen::State::v)
      .def_readwrite("a", &otgen::State::a)
      .def("__repr__", &state_repr);

  py::class_<otgen::Limits>(m, "Limits", "Limits of one axis: vmin < 0 < vmax, amin < 0 < amax")
      .def(py::init([](double vmax, double vmin, double amax, double amin, double jmax) {
             return otgen::Limits{vmax, vmin, amax, amin, jmax};
           }),
           // A limit not given keeps the C++ default (Limits{}).
           py::arg("vmax") = otgen::Limits{}.vmax, py::arg("vmin") = otgen::Limits{}.vmin,
           py::arg("amax") = otgen::Limits{}.amax, py::arg("amin") = otgen::Limits{}.amin,
           py::arg("jmax") = otgen::Limits{}.jmax)
      .def_readwrite("vmax", &otgen::Limits::vmax)
      .def_readwrite("vmin", &otgen::Limits::vmin)
      .def_readwrite("amax", &otgen::Limits::amax)
      .def_readwrite("amin", &otgen::Limits::amin)
      .def_readwrite("jmax", &otgen::Limits::jmax)
      .def("__repr__", &limits_repr);

  py::class_<otgen::PositionExtrema>(m, "PositionExtrema")
      .def_readonly("min", &otgen::PositionExtrema::min)
      .def_readonly("max", &otgen::PositionExtrema::max)
      .def_readonly("time_min", &otgen::PositionExtrema::time_min)
      .def_readonly("time_max", &otgen::PositionExtrema::time_max);

  py::class_<otgen::Profile>(m, "Profile", "One axis' constant-jerk profile")
      .def_readonly("duration", &otgen::Profile::duration)
      .def_property_readonly("brake_duration", &otgen::Profile::brake_duration)
      .def_readonly("t", &otgen::Profile::t, "the 7 phase durations")
      .def_readonly("j", &otgen::Profile::j, "the 7 phase jerks")
      .def_readonly("brake_t", &otgen::Profile::brake_t)
      .def_readonly("brake_j", &otgen::Profile::brake_j)
      .def_readonly("start", &otgen::Profile::start)
      .def_property_readonly("final_state", &otgen::Profile::final_state)
      .def(
          "at_time", [](const otgen::Profile& p, double t) { return p.at_time(t); },
          py::arg("time"))
      .def(
          "jerk_at",
          [](const otgen::Profile& p, double t) {
            double jerk = 0.0;
            p.at_time(t, &jerk);
            return jerk;
          },
          py::arg("time"));
}

void bind_input(py::module_& m) {
  py::class_<Input>(m, "InputParameter",
                    "current, target, limits, enabled and interface hold one value per axis "
                    "(assign whole lists: the lists read back are copies)")
      .def(py::init([](std::size_t dofs) {
             if (dofs > Input::kCapacity) {
               throw py::value_error("at most " + std::to_string(Input::kCapacity) + " axes");
             }
             return Input(dofs);
           }),
           py::arg("dofs"))
      .def_property_readonly("dofs", [](const Input& in) { return in.size(); })
      .def_property(
          "current", [](const Input& in) { return axes(in.current, in.size()); },
          [](Input& in, const py::sequence& s) {
            set_axes(in.current, in.size(), to_states(s), "current");
          })
      .def_property(
          "target", [](const Input& in) { return axes(in.target, in.size()); },
          [](Input& in, const py::sequence& s) {
            set_axes(in.target, in.size(), to_states(s), "target");
          })
      .def_property(
          "limits", [](const Input& in) { return axes(in.limits, in.size()); },
          [](Input& in, const py::object& value) {
            // One Limits for every axis, or a list of them.
            if (py::isinstance<otgen::Limits>(value)) {
              in.limits.fill(value.cast<otgen::Limits>());
              return;
            }
            set_axes(in.limits, in.size(), value.cast<std::vector<otgen::Limits>>(), "limits");
          })
      .def_property(
          "enabled", [](const Input& in) { return axes(in.enabled, in.size()); },
          [](Input& in, const std::vector<bool>& v) {
            set_axes(in.enabled, in.size(), v, "enabled");
          })
      .def_property(
          "synchronized", [](const Input& in) { return axes(in.synchronized, in.size()); },
          [](Input& in, const std::vector<bool>& v) {
            set_axes(in.synchronized, in.size(), v, "synchronized");
          })
      .def_property(
          "interface", [](const Input& in) { return axes(in.interface, in.size()); },
          [](Input& in, const py::object& value) {
            // One interface for every axis, or a list of them.
            if (py::isinstance<otgen::Interface>(value)) {
              in.interface.fill(value.cast<otgen::Interface>());
              return;
            }
            set_axes(in.interface, in.size(), value.cast<std::vector<otgen::Interface>>(),
                     "interface");
          })
      .def_property(
          "target_motion", [](const Input& in) { return axes(in.target_motion, in.size()); },
          [](Input& in, const py::object& value) {
            // One motion for every axis, or a list of them.
            if (py::isinstance<otgen::TargetMotion>(value)) {
              in.target_motion.fill(value.cast<otgen::TargetMotion>());
              return;
            }
            set_axes(in.target_motion, in.size(), value.cast<std::vector<otgen::TargetMotion>>(),
                     "target_motion");
          })
      .def_readwrite("synchronization", &Input::synchronization)
      .def_readwrite("minimum_duration", &Input::minimum_duration)
      .def_readwrite("duration_discretization", &Input::duration_discretization);
}

void check_axis(const Trajectory& t, std::size_t dof) {
  if (dof >= t.size()) throw py::index_error("no axis " + std::to_string(dof));
}

void bind_trajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory")
      .def(py::init<>())
      .def_property_readonly("dofs", &Trajectory::size)
      .def_property_readonly("duration", &Trajectory::duration)
      .def_property_readonly(
          "independent_min_durations",
          [](const Trajectory& t) { return axes(t.independent_min_durations(), t.size()); })
      .def_property_readonly("synchronization_applied", &Trajectory::synchronization_applied)
      .def_property_readonly("phase_fallback", &Trajectory::phase_fallback)
      .def_property_readonly("calculation_duration", &Trajectory::calculation_duration,
                             "microseconds")
      .def(
          "profile",
          [](const Trajectory& t, std::size_t dof) {
            check_axis(t, dof);
            return t.profile(dof);
          },
          py::arg("dof"))
      .def(
          "position_extrema",
          [](const Trajectory& t, std::size_t dof) {
            check_axis(t, dof);
            return t.position_extrema(dof);
          },
          py::arg("dof"))
      .def(
          "first_time_at_position",
          [](const Trajectory& t, std::size_t dof, double position, double after) {
            check_axis(t, dof);
            return t.first_time_at_position(dof, position, after);
          },
          py::arg("dof"), py::arg("position"), py::arg("after") = 0.0, "a time, or None")
      .def(
          "at_time",
          [](const Trajectory& t, double time) {
            std::array<otgen::State, Trajectory::kCapacity> states{};
            t.at_time(time, states);
            return axes(states, t.size());
          },
          py::arg("time"), "the states of all axes at `time`")
      .def("sample", &sample, py::arg("times"),
           "(p, v, a, j): NumPy arrays of shape (len(times), dofs)");

  py::class_<Output>(m, "OutputParameter",
                     "What update gives the control loop; pass the same one"
                     " every cycle")
      .def(py::init<>())
      .def_property_readonly("new_state",
                             [](const Output& o) { return axes(o.new_state, o.trajectory.size()); })
      .def_readonly("trajectory", &Output::trajectory)
      .def_readonly("time", &Output::time)
      .def_readonly("new_calculation", &Output::new_calculation)
      .def_readonly("calculation_duration", &Output::calculation_duration, "microseconds")
      .def("pass_to_input", &Output::pass_to_input, py::arg("input"));
}

void bind_generator(py::module_& m) {
  py::class_<Generator>(m, "Generator")
      .def(py::init<double>(), py::arg("cycle_time"))
      .def_property_readonly("cycle_time", &Generator::cycle_time)
      .def(
          "calculate",
          [](Generator& g, const Input& in) {
            Trajectory t;
            checked(g.calculate(in, t));
            return t;
          },
          py::arg("input"), "the trajectory from input.current to input.target")
      .def(
          "calculate",
          [](Generator& g, const Input& in, Trajectory& t) { return checked(g.calculate(in, t)); },
          py::arg("input"), py::arg("trajectory"))
      .def(
          "update",
          [](Generator& g, const Input& in, Output& out) { return checked(g.update(in, out)); },
          py::arg("input"), py::arg("output"), "one control cycle: Working or Finished");
}

}  // namespace

PYBIND11_MODULE(otgen, m) {
  m.doc() =
      "otgen: time-optimal jerk-limited trajectories (multi-axis, axis "
      "count at run time)";
  m.attr("__version__") = OTGEN_VERSION;
  m.attr("MAX_DOFS") = Input::kCapacity;
  error_type = PyErr_NewExceptionWithDoc("otgen.Error", "An error result; its code is `result`",
                                         PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::handle(error_type);
  bind_enums(m);
  bind_values(m);
  bind_input(m);
  bind_trajectory(m);
  bind_generator(m);
}
