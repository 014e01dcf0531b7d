"""read_datasets gives the sets the CLI lists; fit recovers known coefficients with their errors."""
import hashlib
import json
import os

import numpy as np
import pytest

import roughsphere as rs


def same_as_show(cli, path, got):
    """A set of read_datasets against `datasets show --json` of the same set: every key, the
    points as arrays (numbers through shortest round-trip text on both sides: exact)."""
    want = json.loads(cli("datasets", "show", "--json", "--set", got["name"], path).stdout)
    points = want.pop("points")
    assert {k: v for k, v in got.items() if k != "points"} == want
    assert sorted(got["points"]) == sorted({k for p in points for k in p})
    for key, column in got["points"].items():
        assert isinstance(column, np.ndarray)
        assert column.tolist() == [p[key] for p in points], key


def test_read_datasets_gives_the_sets_the_cli_shows(cli, source_dir):
    path = os.path.join(source_dir, "datasets", "data", "synthetic-full.h5")
    sets = rs.read_datasets(path)
    listing = json.loads(cli("datasets", "list", "--json", path).stdout)["files"][0]["sets"]
    assert [s["name"] for s in sets] == [s["name"] for s in listing]
    for got in sets:
        same_as_show(cli, path, got)
        assert got["synthetic"] is True and got["E1_Pa"] > 0 and got["Eprime_given"] is False


def test_read_datasets_keeps_eprime_provenance_and_input_uncertainty(cli, source_dir, tmp_path):
    # The shipped example import with E' given instead of E1, nu1, E2, nu2 and an [uncertainty]
    # table: nothing of it may read back as 0 or be dropped.
    examples = os.path.join(source_dir, "datasets", "examples")
    meta = open(os.path.join(examples, "example-table.toml")).read()
    for key in ("E1", "nu1", "E2", "nu2"):
        meta = "\n".join(line for line in meta.splitlines() if not line.startswith(key + " "))
    meta += '\nEprime = "113.7 GPa"\n[uncertainty]\nsigma = "10 %"\nc1 = "0.5 GPa"\nload = 0\n'
    (tmp_path / "meta.toml").write_text(meta)
    out = tmp_path / "sets.h5"
    p = cli("datasets", "import", "--csv", os.path.join(examples, "example-table.csv"), "--meta",
            str(tmp_path / "meta.toml"), "--out", str(out), expect_ok=False)
    assert p.returncode == 0, p.stderr
    (got,) = rs.read_datasets(str(out))
    same_as_show(cli, str(out), got)
    assert got["Eprime_given"] is True and got["Eprime_Pa"] == 113.7e9
    assert got["E1_Pa"] is None and got["nu2"] is None  # not given: None, never 0
    assert got["input_uncertainty"] == {"sigma": {"value": 0.1, "relative": True},
                                        "c1": {"value": 0.5e9, "relative": False},
                                        "load": {"value": 0.0, "relative": False}}
    # provenance of the import: the CSV's name, size and SHA-256 (as `sha256sum` prints it)
    csv = os.path.join(examples, "example-table.csv")
    assert got["import"]["source_file"] == "example-table.csv"
    assert got["import"]["source_file_bytes"] == os.path.getsize(csv)
    assert got["import"]["source_file_sha256"] == hashlib.sha256(open(csv, "rb").read()).hexdigest()


def test_read_datasets_names_a_bad_file(tmp_path):
    bad = tmp_path / "not-hdf5.h5"
    bad.write_bytes(b"not an HDF5 file")
    with pytest.raises(ValueError, match="not-hdf5.h5"):
        rs.read_datasets(str(bad))


def compact_points():
    # P0' of the compact model itself (Eq. 17 at the paper's coefficients) over alpha and tau
    r = rs.compact(25e-3, 112e9, np.logspace(-7, -5, 8)[:, None], 0.1, np.logspace(-1, 3, 9))
    return r.alpha.ravel(), r.tau.ravel(), r.P0_ratio.ravel()


def test_fit_recovers_the_coefficients_the_points_came_from():
    alpha, tau, P0 = compact_points()
    (fit,) = rs.fit(alpha, tau, P0_ratio=P0, correlation="eq17")
    # Bahrami, Yovanovich & Culham (2005), Eq. 17: P0' = 1 / (1 + 1.37 alpha tau^-0.075)
    assert fit["estimates"]["eq17[0]"] == pytest.approx(1.37, rel=1e-8)
    assert fit["estimates"]["eq17[1]"] == pytest.approx(0.075, rel=1e-7)
    assert fit["summary"]["status"] == "converged" and fit["summary"]["termination"] == "CONVERGENCE"
    assert fit["summary"]["residual_count"] == alpha.size and fit["summary"]["parameter_count"] == 2


def test_fit_standard_errors_and_covariance_on_noisy_points():
    alpha, tau, P0 = compact_points()
    noise = np.random.default_rng(20261216).normal(0.0, 0.01, P0.size)  # 1 % seeded scatter
    (fit,) = rs.fit(alpha, tau, P0_ratio=P0 * (1 + noise), correlation="eq17")
    assert fit["fitted"] == ["eq17[0]", "eq17[1]"]
    se = np.array([fit["standard_errors"][k] for k in fit["fitted"]])
    cov = fit["covariance"]
    assert cov.shape == (2, 2) and np.allclose(cov, cov.T)
    assert np.allclose(np.sqrt(np.diag(cov)), se, rtol=1e-12)
    # 1 % scatter on 72 points: the estimates sit within a few standard errors of the truth
    assert abs(fit["estimates"]["eq17[0]"] - 1.37) < 5 * se[0]
    assert abs(fit["estimates"]["eq17[1]"] - 0.075) < 5 * se[1]
    assert 0 < se[0] < 0.1


def test_fit_refuses_bad_points():
    alpha, tau, P0 = compact_points()
    with pytest.raises(ValueError):
        rs.fit(alpha, tau, P0_ratio=-P0, correlation="eq17")
    with pytest.raises(ValueError, match="P0_ratio: give one number per point"):
        rs.fit(alpha, tau, P0_ratio=P0[:3], correlation="eq17")
    with pytest.raises(ValueError, match="eq99"):
        rs.fit(alpha, tau, P0_ratio=P0, correlation="eq99")
