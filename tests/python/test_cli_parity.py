"""The bindings give the numbers of `roughsphere solve --json` on the same cases, key by key.

Both call the same library functions, so the only differences allowed are none at all in
practice; 1e-12 relative leaves room for nothing but the last bit.
"""
import math

import pytest

import roughsphere as rs

# rho_m, Eprime_Pa, sigma_m, m, F_N: the CLI's reference case (25 mm, 112 GPa, 1 um, 0.1, 100 N),
# a light load on a rough surface (P0' small: compact's outside_validity region), a heavy one.
CASES = [
    (25e-3, 112e9, 1e-6, 0.1, 100.0),
    (12.7e-3, 65e9, 6e-6, 0.2, 0.05),
    (38e-3, 210e9, 0.2e-6, 0.05, 1000.0),
]


def cli_args(rho, E, sigma, m, F):
    # SI floats written with their unit: the CLI parses them to the same doubles.
    return ["--rho", f"{rho!r}m", "--Eprime", f"{E!r}Pa", "--sigma", f"{sigma!r}m", "--m", repr(m), "--F", f"{F!r}N"]


def assert_same(result, expected, path=""):
    for key, want in expected.items():
        if key == "seconds":
            continue  # wall time of the solve
        assert key in result, f"{path}{key} missing from the Python result"
        got = result[key]
        if isinstance(want, dict):
            assert_same(got, want, path + key + ".")
        elif want is None:  # JSON has no infinity: lambda_star is null without a softening point
            assert got is None or not math.isfinite(got), f"{path}{key}: {got}"
        elif isinstance(want, str):
            assert got == want, f"{path}{key}"
        elif isinstance(want, list):  # u_num's grids, Monte Carlo's coverage intervals
            assert list(got) == pytest.approx(want, rel=1e-12, abs=0.0), f"{path}{key}"
        else:
            assert got == pytest.approx(want, rel=1e-12, abs=0.0), f"{path}{key}"


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("model", ["hertz", "compact"])
def test_closed_form_models_match_the_cli(solve_json, model, case):
    expected = solve_json("--model", model, *cli_args(*case))
    assert_same(getattr(rs, model)(*case), expected)


@pytest.mark.parametrize("case", CASES)
def test_compact_alternative_radius_matches_the_cli(solve_json, case):
    expected = solve_json("--model", "compact", "--radius-correlation", "alt", *cli_args(*case))
    assert_same(rs.compact(*case, radius_correlation="alt"), expected)


@pytest.mark.parametrize("case", CASES)
def test_full_model_matches_the_cli(solve_json, case):
    expected = solve_json("--model", "full", "--c1", "6270000000.0Pa", "--c2", "-0.23", *cli_args(*case))
    assert_same(rs.full(*case, c1_Pa=6.27e9, c2=-0.23), expected)
    expected = solve_json("--model", "full", "--Hmic", "3000000000.0Pa", "--nodes", "200", *cli_args(*case))
    assert_same(rs.full(*case, H_mic_Pa=3e9, nodes=200), expected)


@pytest.mark.parametrize("case", CASES)
def test_greenwood_tripp_matches_the_cli(solve_json, case):
    expected = solve_json("--model", "gt", "--mu", "5.0", "--tolerance", "0.0001", *cli_args(*case))
    assert_same(rs.gt(*case, mu=5.0, tolerance=1e-4), expected)
    expected = solve_json("--model", "gt", "--eta", "10000000000.0 1/m^2", "--beta", "2e-05m", *cli_args(*case))
    assert_same(rs.gt(*case, eta_per_m2=1e10, beta_m=20e-6), expected)


def test_an_array_element_is_the_scalar_call(solve_json):
    # One array call over the cases gives, element by element, what the CLI gives for each.
    columns = [list(c) for c in zip(*CASES)]
    r = rs.compact(*columns)
    for i, case in enumerate(CASES):
        expected = solve_json("--model", "compact", *cli_args(*case))
        assert r.a_L_ratio[i] == pytest.approx(expected["a_L_ratio"], rel=1e-12, abs=0.0)
        assert r.kappa_m[i] == pytest.approx(expected["kappa_m"], rel=1e-12, abs=0.0)
        assert r.status[i] == expected["status"]
        assert r.message[i] == expected["message"]


@pytest.mark.parametrize("case", CASES)
def test_extended_model_matches_the_cli(solve_json, case):
    expected = solve_json("--model", "extended", "--c1", "6270000000.0Pa", "--c2", "-0.23", *cli_args(*case))
    assert_same(rs.extended(*case, c1_Pa=6.27e9, c2=-0.23), expected)
    expected = solve_json("--model", "extended", "--Hmic", "3000000000.0Pa", *cli_args(*case))
    assert_same(rs.extended(*case, H_mic_Pa=3e9), expected)


def test_u_num_is_the_clis_and_present():
    # Not skipped any more: a usable full solve carries the CLI's u_num object (checked key by key
    # in test_full_model_matches_the_cli); here, that it is there and positive.
    r = rs.full(*CASES[0], c1_Pa=6.27e9, c2=-0.23)
    assert r.u_num["grids"][0] > r.u_num["grids"][1] > r.u_num["grids"][2]
    assert r.u_num["a_L_ratio"] > 0 and r.u_num["gci"]["a_L_ratio"]["gci_relative"] > 0
    # u_num=False skips the two coarser solves
    assert rs.full(*CASES[0], c1_Pa=6.27e9, c2=-0.23, u_num=False).u_num is None


# Units of the CLI's --u-NAME values (SI, absolute) by Python argument name.
U_OPTIONS = {"rho_m": ("rho", "m"), "Eprime_Pa": ("Eprime", "Pa"), "sigma_m": ("sigma", "m"), "m": ("m", ""),
             "F_N": ("F", "N"), "c1_Pa": ("c1", "Pa"), "c2": ("c2", ""), "H_mic_Pa": ("Hmic", "Pa"),
             "mu": ("mu", ""), "eta_per_m2": ("eta", " 1/m^2"), "beta_m": ("beta", "m")}


def u_args(u):
    args = []
    for name, value in u.items():
        option, unit = U_OPTIONS[name]
        args += [f"--u-{option}", f"{value!r}{unit}"]
    return args


@pytest.mark.parametrize("model", ["hertz", "compact"])
def test_linear_propagation_matches_the_cli(solve_json, model):
    u = {"sigma_m": 1e-7, "F_N": 2.0, "rho_m": 1e-4, "m": 0.01, "Eprime_Pa": 2e9}
    expected = solve_json("--model", model, *cli_args(*CASES[0]), *u_args(u))
    got = getattr(rs, model)(*CASES[0], u=u)
    assert_same(got, expected)
    assert got.uncertainty["method"] == "linear" and got.uncertainty["derivatives"] == "automatic"


def test_monte_carlo_propagation_matches_the_cli(solve_json):
    # The same portable generator and seed: the same draws, so the same statistics to 1e-12.
    u = {"sigma_m": 1e-7, "m": 0.01}
    expected = solve_json("--model", "compact", *cli_args(*CASES[0]), *u_args(u), "--uncertainty", "monte-carlo",
                          "--samples", "500", "--seed", "7")
    got = rs.compact(*CASES[0], u=u, uncertainty="monte-carlo", samples=500, seed=7)
    assert_same(got, expected)
    assert got.uncertainty["samples"] == 500 and got.uncertainty["seed"] == 7
    assert got.uncertainty["coverage_95"]["a_L_m"][0] < got.a_L_m < got.uncertainty["coverage_95"]["a_L_m"][1]


def test_propagation_through_the_full_models_matches_the_cli(solve_json):
    u = {"sigma_m": 1e-7, "c1_Pa": 5e8, "c2": 0.02}
    expected = solve_json("--model", "full", "--c1", "6270000000.0Pa", "--c2", "-0.23", *cli_args(*CASES[0]), *u_args(u))
    got = rs.full(*CASES[0], c1_Pa=6.27e9, c2=-0.23, u=u)
    assert_same(got, expected)
    assert got.uncertainty["derivatives"] == "central differences"
    u = {"mu": 0.5, "F_N": 1.0}
    expected = solve_json("--model", "gt", "--mu", "5.0", *cli_args(*CASES[0]), *u_args(u))
    assert_same(rs.gt(*CASES[0], mu=5.0, u=u), expected)
