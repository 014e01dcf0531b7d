"""Scalars give floats; arrays broadcast with NumPy's rules and give arrays of that shape."""
import math

import numpy as np
import pytest

import roughsphere as rs

BASE = dict(rho_m=25e-3, Eprime_Pa=112e9, sigma_m=1e-6, m=0.1, F_N=100.0)


def test_scalar_inputs_give_floats_and_a_status_string():
    r = rs.compact(**BASE)
    assert isinstance(r.a_L_ratio, float) and isinstance(r.status, str)
    assert r.status == "converged" and r.message == ""
    assert r["a_L_m"] == r.a_L_m and "kappa_m" in r and "status" in r.keys()
    # 0-d NumPy values are scalars too
    assert isinstance(rs.compact(**{**BASE, "F_N": np.float64(100.0)}).a_L_ratio, float)


def test_inputs_broadcast_to_one_shape_element_by_element():
    sigma = np.array([0.5e-6, 1e-6, 2e-6])  # shape (3,)
    load = np.array([[10.0], [100.0]])       # shape (2, 1)
    r = rs.compact(25e-3, 112e9, sigma, 0.1, load)
    assert r.a_L_ratio.shape == (2, 3) and r.status.shape == (2, 3) and r.message.shape == (2, 3)
    assert r.inputs["sigma_m"].shape == (2, 3)
    for i in range(2):
        for j in range(3):
            one = rs.compact(25e-3, 112e9, sigma[j], 0.1, load[i, 0])
            for key in ("alpha", "tau", "P0_Pa", "a_L_m", "gamma", "kappa_m", "omega_b_edge_m"):
                assert r[key][i, j] == one[key]  # the same double: the same library call
            assert r.status[i, j] == one.status


def test_lists_and_integer_arrays_are_numbers():
    r = rs.hertz(25e-3, 112e9, 1e-6, 0.1, [1, 10, 100])
    assert r.a_H_m.shape == (3,)
    # Hertz: a_H = (3 F rho / (4 E'))^(1/3)
    assert r.a_H_m[2] == pytest.approx((0.75 * 100 * 25e-3 / 112e9) ** (1 / 3), rel=1e-14)


def test_empty_and_thread_counts():
    assert rs.compact(25e-3, 112e9, 1e-6, 0.1, np.array([])).a_L_ratio.shape == (0,)
    loads = np.linspace(1.0, 1000.0, 5000)
    one = rs.compact(25e-3, 112e9, 1e-6, 0.1, loads, threads=1)
    many = rs.compact(25e-3, 112e9, 1e-6, 0.1, loads, threads=3)
    assert np.array_equal(one.a_L_ratio, many.a_L_ratio) and np.array_equal(one.status, many.status)


def test_shapes_that_do_not_broadcast_are_a_value_error():
    with pytest.raises(ValueError):
        rs.compact(25e-3, 112e9, np.ones(3) * 1e-6, 0.1, np.ones(4))


def test_a_case_that_does_not_converge_is_nan_with_its_status():
    # With one Newton iteration (and four in each fallback) the full model does not converge on
    # some smooth, lightly loaded cases (found by scanning this grid): those are NaN in every
    # number and "not_converged" with the solver's reason; the others are finite and converged.
    sigma = np.logspace(-8, -3.5, 10)[:, None]
    loads = np.logspace(-3, 3, 13)
    r = rs.full(25e-3, 112e9, sigma, 0.1, loads, c1_Pa=6.27e9, c2=-0.23, max_iterations=1)
    failed = r.status == "not_converged"
    assert 0 < failed.sum() < failed.size
    for key in ("alpha", "P0_Pa", "a_L_ratio", "kappa_m", "iterations", "u0_m"):
        assert np.isnan(r[key][failed]).all() and np.isfinite(r[key][r.status == "converged"]).all()
    assert all(m for m in r.message[failed])
    # the same case alone, as a scalar call
    i, j = np.argwhere(failed)[0]
    s = rs.full(25e-3, 112e9, sigma[i, 0], 0.1, loads[j], c1_Pa=6.27e9, c2=-0.23, max_iterations=1)
    assert s.status == "not_converged" and math.isnan(s.a_L_ratio) and s.message == r.message[i, j]
    # ... and with the default iteration limit it converges
    assert rs.full(25e-3, 112e9, sigma[i, 0], 0.1, loads[j], c1_Pa=6.27e9, c2=-0.23).status == "converged"


def test_outside_validity_keeps_the_numbers_and_says_so():
    # alpha ~ 200: P0' below the 0.01 that Eqs. 17-18 were fitted on (the CLI prints the same)
    r = rs.compact(12.7e-3, 65e9, [6e-6, 1e-6], 0.2, 0.05)
    assert list(r.status) == ["outside_validity", "converged"]
    assert r.P0_ratio[0] < 0.01 and np.isfinite(r.a_L_ratio).all()
    assert "below 0.01" in r.message[0] and r.message[1] == ""


def test_u_num_of_an_array_call_is_each_elements():
    # Arrays: one array per output, element i the scalar call's u_num for element i (the same
    # library calls); an unusable element's u_num is NaN (not_converged there).
    loads = np.array([1.0, 100.0])
    r = rs.full(25e-3, 112e9, 1e-6, 0.1, loads, c1_Pa=6.27e9, c2=-0.23)
    assert sorted(r.u_num) == sorted(["P0_Pa", "P0_ratio", "a_L_m", "a_L_ratio", "kappa_m", "kappa_ratio"])
    for i, F in enumerate(loads):
        one = rs.full(25e-3, 112e9, 1e-6, 0.1, F, c1_Pa=6.27e9, c2=-0.23).u_num
        for key, column in r.u_num.items():
            assert column.shape == (2,) and column[i] == one[key]
    assert rs.full(25e-3, 112e9, 1e-6, 0.1, loads, c1_Pa=6.27e9, c2=-0.23, u_num=False).u_num is None


def test_extended_outside_its_envelope_is_marked_per_element():
    # The extended model was fitted on 1e-3 <= alpha <= 100 (docs/extended-model.md): the lightest
    # load here has alpha above 100 (alpha grows as F^(-2/3)), so its status is outside_validity
    # while the numbers are still computed; the heavier ones are converged.
    r = rs.extended(25e-3, 112e9, 1e-6, 0.1, np.array([1e-3, 100.0]), c1_Pa=6.27e9, c2=-0.23)
    assert r.alpha[0] > 100 and r.status[0] == "outside_validity" and math.isfinite(r.a_L_ratio[0])
    assert "alpha" in r.message[0]
    assert r.status[1] == "converged" and r.message[1] == ""
