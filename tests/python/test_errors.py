"""Invalid input raises ValueError with the message the CLI prints after the option's name, and
for an array the index of the first bad element."""
import numpy as np
import pytest

import roughsphere as rs

from test_cli_parity import cli_args


def cli_message(cli, option, *args):
    p = cli("solve", *args, expect_ok=False)
    assert p.returncode == 2
    prefix = f"roughsphere: {option}: "
    assert p.stderr.startswith(prefix), p.stderr
    return p.stderr[len(prefix):].strip()


@pytest.mark.parametrize(
    "case,option,name",
    [
        ((25e-3, 112e9, 1e-6, 0.1, -3.0), "--F", "F_N"),
        ((25e-3, 112e9, 1e-6, 0.0, 10.0), "--m", "m"),
        ((25e-3, -5.0, 1e-6, 0.1, 10.0), "--Eprime", "Eprime_Pa"),
        ((25e-3, 112e9, 2e-3, 0.1, 10.0), "--sigma", "sigma_m"),
    ],
)
def test_the_message_is_the_clis(cli, case, option, name):
    expected = cli_message(cli, option, "--model", "compact", *cli_args(*case))
    with pytest.raises(ValueError) as scalar:
        rs.compact(*case)
    assert str(scalar.value) == f"{name}: {expected}"
    # In an array (two good cases, then the bad one): the same message and the element's index
    good = (25e-3, 112e9, 1e-6, 0.1, 10.0)
    columns = [np.array([good[k], good[k], case[k]]) for k in range(5)]
    with pytest.raises(ValueError) as array:
        rs.compact(*columns)
    assert str(array.value) == f"{name}: {expected} (element 2)"


def test_a_multi_dimensional_index_and_the_first_bad_element():
    loads = np.full((3, 4), 10.0)
    loads[2, 1] = -1.0
    loads[1, 3] = np.nan  # the first in C order
    with pytest.raises(ValueError, match=r"^F_N: load_N = nan N .* \(element \(1, 3\)\)$"):
        rs.hertz(25e-3, 112e9, 1e-6, 0.1, loads)


def test_full_model_parameters(cli):
    expected = cli_message(cli, "--c2", "--model", "full", "--c1", "6e9Pa", "--c2", "0.5",
                           *cli_args(25e-3, 112e9, 1e-6, 0.1, 10.0))
    with pytest.raises(ValueError) as e:
        rs.full(25e-3, 112e9, 1e-6, 0.1, 10.0, c1_Pa=6e9, c2=0.5)
    assert str(e.value) == f"c2: {expected}"
    with pytest.raises(ValueError, match="c1_Pa and c2"):
        rs.full(25e-3, 112e9, 1e-6, 0.1, 10.0, c1_Pa=6e9)
    with pytest.raises(ValueError, match="mu, or eta_per_m2 and beta_m"):
        rs.gt(25e-3, 112e9, 1e-6, 0.1, 10.0, mu=5.0, beta_m=1e-5)


def test_text_is_not_a_number():
    with pytest.raises(ValueError, match="^F_N: not a number"):
        rs.compact(25e-3, 112e9, 1e-6, 0.1, "100N")  # no unit strings: SI floats
    with pytest.raises(ValueError, match="radius_correlation"):
        rs.compact(25e-3, 112e9, 1e-6, 0.1, 10.0, radius_correlation="eq99")


@pytest.mark.parametrize("threads", [-5, 1025, 10**30])
def test_threads_out_of_range_name_the_value_and_range(threads):
    # The bounds of the CLI's --threads (sweep, scene run): 0 (one per core) to 1024.
    with pytest.raises(ValueError, match=rf"^threads: threads = {threads} is outside \[0, 1024\]"):
        rs.compact(25e-3, 112e9, 1e-6, 0.1, [1.0, 2.0], threads=threads)
    with pytest.raises(ValueError, match=r"^threads: 2.5 is not an integer"):
        rs.hertz(25e-3, 112e9, 1e-6, 0.1, 1.0, threads=2.5)


def test_threads_zero_and_numpy_integers_are_accepted():
    loads = np.logspace(0, 2, 5)
    one = rs.compact(25e-3, 112e9, 1e-6, 0.1, loads, threads=np.int64(1))
    every_core = rs.compact(25e-3, 112e9, 1e-6, 0.1, loads, threads=0)
    assert one.a_L_m.tolist() == every_core.a_L_m.tolist()


def test_extended_model_parameters(cli):
    expected = cli_message(cli, "--c1", "--model", "extended", "--c1", "1e3Pa", "--c2", "-0.2",
                           *cli_args(25e-3, 112e9, 1e-6, 0.1, 10.0))
    with pytest.raises(ValueError) as e:
        rs.extended(25e-3, 112e9, 1e-6, 0.1, 10.0, c1_Pa=1e3, c2=-0.2)
    assert str(e.value) == f"c1_Pa: {expected}"
    with pytest.raises(ValueError) as e:
        rs.extended(25e-3, 112e9, 1e-6, 0.1, [10.0, 10.0], c1_Pa=[6e9, 1e3], c2=-0.2)
    assert str(e.value) == f"c1_Pa: {expected} (element 1)"
    with pytest.raises(ValueError, match="c1_Pa and c2"):
        rs.extended(25e-3, 112e9, 1e-6, 0.1, 10.0)


def test_a_call_wide_option_has_no_element_index(cli):
    expected = cli_message(cli, "--tolerance", "--model", "full", "--c1", "6e9Pa", "--c2", "-0.2",
                           "--tolerance", "0.5", *cli_args(25e-3, 112e9, 1e-6, 0.1, 10.0))
    with pytest.raises(ValueError) as e:
        rs.full(25e-3, 112e9, 1e-6, 0.1, [10.0, 20.0], c1_Pa=6e9, c2=-0.2, tolerance=0.5)
    assert str(e.value) == f"tolerance: {expected}"


def test_uncertainty_arguments_are_checked():
    case = (25e-3, 112e9, 1e-6, 0.1, 10.0)
    with pytest.raises(ValueError, match=r"^u: 'sigma' is not an input name"):
        rs.compact(*case, u={"sigma": 1e-7})  # the Python names: sigma_m
    with pytest.raises(ValueError, match=r"^u: c1_Pa is not an input of this call"):
        rs.compact(*case, u={"c1_Pa": 1e8})
    with pytest.raises(ValueError, match=r"^u\['sigma_m'\]: .*negative|^u\['sigma_m'\]: .*-1e-07"):
        rs.compact(*case, u={"sigma_m": -1e-7})
    with pytest.raises(ValueError, match=r"^F_N: the input-uncertainty propagation \(u=\) takes scalar inputs"):
        rs.compact(25e-3, 112e9, 1e-6, 0.1, [10.0, 20.0], u={"sigma_m": 1e-7})
    with pytest.raises(ValueError, match=r"^samples: 10 is out of range: 100..10000000"):
        rs.compact(*case, u={"sigma_m": 1e-7}, uncertainty="monte-carlo", samples=10)
    with pytest.raises(ValueError, match=r"^uncertainty: 'exact' is not linear or monte-carlo"):
        rs.compact(*case, u={"sigma_m": 1e-7}, uncertainty="exact")
    with pytest.raises(ValueError, match=r"^u: the input-uncertainty propagation covers"):
        rs.extended(*case, c1_Pa=6e9, c2=-0.2, u={"sigma_m": 1e-7})


@pytest.mark.parametrize(
    "options,kwargs,option,name",
    [
        (["--mu", "1e9"], dict(mu=1e9), "--mu", "mu"),
        (["--eta", "-1 1/m^2", "--beta", "2e-5m"], dict(eta_per_m2=-1.0, beta_m=2e-5), "--eta", "eta_per_m2"),
        (["--eta", "1e10 1/m^2", "--beta", "-1m"], dict(eta_per_m2=1e10, beta_m=-1.0), "--beta", "beta_m"),
    ],
)
def test_greenwood_tripp_parameters(cli, options, kwargs, option, name):
    case = (25e-3, 112e9, 1e-6, 0.1, 10.0)
    expected = cli_message(cli, option, "--model", "gt", *options, *cli_args(*case))
    with pytest.raises(ValueError) as e:
        rs.gt(*case, **kwargs)
    assert str(e.value) == f"{name}: {expected}"


@pytest.mark.parametrize("u", [{"F_N": 100.0}, {"F_N": 50.0}, {"sigma_m": 5e-6}])
def test_an_uncertainty_not_below_its_value_is_refused_as_by_the_cli(u):
    # The CLI refuses --u-F 50N on F = 50 N (units::standard_uncertainty_problem): so does Python.
    with pytest.raises(ValueError, match="not below the value itself"):
        rs.compact(0.025, 112e9, 1.2e-6, 0.1, 50.0, u=u)
    # Just below the value is a (poor) standard uncertainty, accepted.
    ok = rs.compact(0.025, 112e9, 1.2e-6, 0.1, 50.0, u={"F_N": 49.0})
    assert ok["status"] == "converged"
