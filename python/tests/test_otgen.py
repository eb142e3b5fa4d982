"""pytest suite of the Python module: the binding, not the solver (tests/ checks that)."""
import math

import numpy as np
import pytest

import otgen

LIMITS = otgen.Limits(vmax=1.0, vmin=-1.0, amax=1.0, amin=-1.0, jmax=1.0)


def two_axis_input(sync=otgen.Synchronization.Time):
    inp = otgen.InputParameter(2)
    inp.current = [otgen.State(0.0), (1.0, 0.0, 0.0)]  # a State or a (p, v, a) tuple
    inp.target = [otgen.State(10.0), otgen.State(-2.0)]
    inp.limits = LIMITS  # one Limits for every axis
    inp.synchronization = sync
    return inp


def test_calculate_known_duration_and_end_state():
    # Axis 0 reaches every limit: 2 s up, 8 s at vmax, 2 s down.
    trajectory = otgen.Generator(0.001).calculate(two_axis_input())
    assert trajectory.dofs == 2
    assert trajectory.duration == pytest.approx(12.0, rel=1e-12)
    assert trajectory.synchronization_applied == otgen.Synchronization.Time
    assert trajectory.independent_min_durations[0] == pytest.approx(12.0, rel=1e-12)
    assert trajectory.independent_min_durations[1] < 12.0
    for state, goal in zip(trajectory.at_time(trajectory.duration), [10.0, -2.0]):
        assert state.p == pytest.approx(goal, abs=1e-9)
        assert state.v == pytest.approx(0.0, abs=1e-9)
    profile = trajectory.profile(0)
    assert profile.duration == pytest.approx(12.0)
    assert sum(profile.t) == pytest.approx(12.0)
    assert profile.final_state.p == pytest.approx(10.0)
    with pytest.raises(IndexError):
        trajectory.profile(2)


def test_calculate_into_trajectory_returns_result():
    trajectory = otgen.Trajectory()
    assert otgen.Generator(0.001).calculate(two_axis_input(), trajectory) == otgen.Result.Working
    assert trajectory.duration == pytest.approx(12.0)


def test_sample_arrays():
    trajectory = otgen.Generator(0.001).calculate(two_axis_input())
    times = np.linspace(0.0, trajectory.duration, 1201)
    p, v, a, j = trajectory.sample(times)
    for array in (p, v, a, j):
        assert array.shape == (1201, 2)
        assert array.dtype == np.float64
    assert p[0].tolist() == [0.0, 1.0]
    assert p[-1] == pytest.approx([10.0, -2.0], abs=1e-9)
    assert np.all(np.abs(v) <= 1.0 + 1e-12)
    assert np.all(np.abs(a) <= 1.0 + 1e-12)
    assert np.all(np.abs(j) <= 1.0 + 1e-12)
    # The samples agree with at_time and with integrating the velocity.
    middle = trajectory.at_time(times[600])
    assert p[600, 0] == middle[0].p and v[600, 1] == middle[1].v
    assert np.trapz(v[:, 0], times) == pytest.approx(10.0, rel=1e-4)
    # Lists convert too.
    assert trajectory.sample([0.0, 1.0])[0].shape == (2, 2)
    with pytest.raises(ValueError):
        trajectory.sample(np.zeros((2, 2)))


def test_update_loop_follows_and_finishes():
    generator = otgen.Generator(0.01)
    inp = two_axis_input()
    out = otgen.OutputParameter()
    cycles = 0
    result = otgen.Result.Working
    while result == otgen.Result.Working:
        result = generator.update(inp, out)
        assert out.new_calculation == (cycles == 0)  # planned once, then followed
        out.pass_to_input(inp)
        cycles += 1
        assert cycles < 10000
    assert result == otgen.Result.Finished
    assert cycles in (1200, 1201)  # 12 s of 10 ms cycles, up to the rounding of the time sum
    assert [s.p for s in inp.current] == pytest.approx([10.0, -2.0], abs=1e-9)


def test_error_result_raises_with_code():
    inp = two_axis_input()
    inp.limits = [LIMITS, otgen.Limits(vmax=1.0, vmin=-1.0, amax=1.0, amin=-1.0, jmax=-1.0)]
    with pytest.raises(otgen.Error) as info:
        otgen.Generator(0.001).calculate(inp)
    assert info.value.result == otgen.Result.ErrorJerkLimit
    assert isinstance(info.value, RuntimeError)
    inp = two_axis_input()
    inp.target = [otgen.State(math.nan), otgen.State(0.0)]
    with pytest.raises(otgen.Error) as info:
        otgen.Generator(0.001).update(inp, otgen.OutputParameter())
    assert info.value.result == otgen.Result.ErrorNonFiniteInput


def test_per_axis_fields():
    inp = otgen.InputParameter(3)
    assert inp.dofs == 3
    assert inp.enabled == [True, True, True]
    assert inp.interface == [otgen.Interface.Position] * 3
    inp.enabled = [True, False, True]
    inp.interface = [otgen.Interface.Position, otgen.Interface.Position, otgen.Interface.Velocity]
    assert inp.enabled == [True, False, True]
    inp.current[0].p = 5.0  # a copy: the input is unchanged
    assert inp.current[0].p == 0.0
    with pytest.raises(ValueError):
        inp.current = [otgen.State()] * 2
    with pytest.raises(ValueError):
        inp.target = [(1.0, 2.0)] * 3
    with pytest.raises(ValueError):
        otgen.InputParameter(otgen.MAX_DOFS + 1)


def test_disabled_axis_and_velocity_interface():
    inp = otgen.InputParameter(3)
    inp.current = [otgen.State()] * 3
    inp.target = [otgen.State(1.0), otgen.State(5.0), otgen.State(0.0, 0.5)]
    inp.limits = LIMITS
    inp.enabled = [True, False, True]
    inp.interface = [otgen.Interface.Position, otgen.Interface.Position, otgen.Interface.Velocity]
    inp.synchronization = otgen.Synchronization.None_
    trajectory = otgen.Generator(0.001).calculate(inp)
    end = trajectory.at_time(trajectory.duration)
    assert end[0].p == pytest.approx(1.0)
    assert end[1].p == 0.0  # disabled: holds its state
    assert end[2].v == pytest.approx(0.5)


def test_phase_synchronization_reports_what_was_applied():
    inp = otgen.InputParameter(2)
    inp.current = [otgen.State(), otgen.State()]
    inp.target = [otgen.State(2.0), otgen.State(1.0)]  # collinear, at rest
    inp.limits = LIMITS
    inp.synchronization = otgen.Synchronization.Phase
    trajectory = otgen.Generator(0.001).calculate(inp)
    assert trajectory.synchronization_applied == otgen.Synchronization.Phase
    assert trajectory.phase_fallback == otgen.PhaseFallback.None_
    p, _, _, _ = trajectory.sample(np.linspace(0.0, trajectory.duration, 50))
    assert p[:, 1] == pytest.approx(p[:, 0] / 2.0, abs=1e-12)  # on the straight line


def test_limits_have_no_silent_defaults():
    assert math.isnan(otgen.Limits().jmax)
    inp = two_axis_input()
    inp.limits = [LIMITS, otgen.Limits(vmax=1.0, vmin=-1.0, amax=1.0, amin=-1.0)]  # no jmax
    with pytest.raises(otgen.Error) as info:
        otgen.Generator(0.001).calculate(inp)
    assert info.value.result == otgen.Result.ErrorMissingLimit
    # A velocity axis needs no velocity limits.
    inp = otgen.InputParameter(1)
    inp.current = [otgen.State()]
    inp.target = [otgen.State(0.0, 0.5)]
    inp.limits = otgen.Limits(amax=1.0, amin=-1.0, jmax=1.0)
    inp.interface = otgen.Interface.Velocity
    assert otgen.Generator(0.001).calculate(inp).at_time(10.0)[0].v == pytest.approx(0.5)


def test_minimum_duration_and_discrete_duration():
    inp = two_axis_input()
    inp.minimum_duration = 13.0
    assert otgen.Generator(0.001).calculate(inp).duration == pytest.approx(13.0)
    inp = otgen.InputParameter(1)
    inp.current = [otgen.State()]
    inp.target = [otgen.State(1.0)]
    inp.limits = LIMITS
    inp.duration_discretization = otgen.DurationDiscretization.Discrete
    generator = otgen.Generator(0.3)
    assert generator.cycle_time == 0.3
    duration = generator.calculate(inp).duration
    assert duration / 0.3 == pytest.approx(round(duration / 0.3), abs=1e-9)
    inp.minimum_duration = -1.0
    with pytest.raises(otgen.Error) as info:
        generator.calculate(inp)
    assert info.value.result == otgen.Result.ErrorInvalidInput


def test_unsynchronized_axis_takes_its_own_time():
    inp = two_axis_input()
    inp.synchronized = [True, False]
    assert inp.synchronized == [True, False]
    trajectory = otgen.Generator(0.001).calculate(inp)
    assert trajectory.profile(1).duration < trajectory.duration == pytest.approx(12.0)


def test_position_extrema_and_first_time_at_position():
    inp = otgen.InputParameter(1)
    inp.current = [otgen.State(0.0, 1.0)]  # moving away from the target first
    inp.target = [otgen.State(-1.0)]
    inp.limits = LIMITS
    trajectory = otgen.Generator(0.001).calculate(inp)
    extrema = trajectory.position_extrema(0)
    assert extrema.max > 0.0 and extrema.min == pytest.approx(-1.0)
    p, v, _, _ = trajectory.sample([extrema.time_max])
    assert p[0, 0] == pytest.approx(extrema.max) and v[0, 0] == pytest.approx(0.0, abs=1e-9)
    time = trajectory.first_time_at_position(0, -0.5)
    assert trajectory.at_time(time)[0].p == pytest.approx(-0.5)
    assert trajectory.first_time_at_position(0, 5.0) is None
    assert trajectory.calculation_duration >= 0.0
    with pytest.raises(IndexError):
        trajectory.position_extrema(1)


def test_moving_target_is_met_in_its_state_then():
    inp = otgen.InputParameter(1)
    inp.current = [otgen.State()]
    inp.target = [otgen.State(1.0, 0.5)]  # 1 ahead, moving on at 0.5
    inp.limits = otgen.Limits(1.0, -1.0, 1.0, -1.0, 1.0)
    inp.target_motion = otgen.TargetMotion.Moving
    assert inp.target_motion == [otgen.TargetMotion.Moving]
    trajectory = otgen.Generator(0.001).calculate(inp)
    end = trajectory.at_time(trajectory.duration)[0]
    assert end.p == pytest.approx(1.0 + 0.5 * trajectory.duration, abs=1e-12)
    assert end.v == pytest.approx(0.5, abs=1e-12)
    inp.target = [otgen.State(1.0, 1.5)]  # faster than the axis may move
    with pytest.raises(otgen.Error) as info:
        otgen.Generator(0.001).calculate(inp)
    assert info.value.result == otgen.Result.ErrorTargetBeyondLimits
