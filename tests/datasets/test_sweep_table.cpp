// The sweep table: named double columns with units, one status per row, file attributes.
#include <catch2/catch.hpp>
#include <cmath>

#include "example_sets.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;
using datasets::Overwrite;
using datasets::SweepTable;
using Catch::Matchers::Contains;

namespace {
SweepTable example_table() {
  SweepTable t;
  t.generator = "test fixture";
  t.version = "0.0.1";
  t.grid = "alpha 3 points x tau 1 point";
  t.status = {"converged", "converged", "not_converged"};
  // Column order deliberately not alphabetical: the file must keep it.
  t.add_column("tau", "1", {100.0, 100.0, 100.0});
  t.add_column("alpha", "1", {0.01, 0.1, 1.0});
  t.add_column("a_L_m", "m", {1e-4, 1.1e-4, std::nan("")});
  t.add_column("P0_Pa", "Pa", {1.2e9, 1.0e9, std::nan("")});
  return t;
}
}  // namespace

TEST_CASE("a sweep table round-trips with column order, units, status and NaN rows",
          "[datasets][sweep]") {
  test::TempDir dir;
  const SweepTable t = example_table();
  REQUIRE(datasets::validation_errors(t).empty());
  const auto path = dir / "sweep.h5";
  datasets::write_sweep_table(path, t, Overwrite::refuse);
  const SweepTable r = datasets::read_sweep_table(path);
  CHECK(r.generator == t.generator);
  CHECK(r.version == t.version);
  CHECK(r.grid == t.grid);
  CHECK(r.status == t.status);
  REQUIRE(r.columns.size() == 4);
  CHECK(r.columns[0].name == "tau");
  CHECK(r.columns[1].name == "alpha");
  CHECK(r.column("alpha").values == t.column("alpha").values);
  CHECK(r.column("a_L_m").units == "m");
  CHECK(r.column("P0_Pa").values[1] == 1.0e9);
  CHECK(std::isnan(r.column("P0_Pa").values[2]));
  CHECK_THROWS_WITH(r.column("gamma"), Contains("no column 'gamma'") && Contains("alpha"));
  CHECK_THROWS_WITH(datasets::write_sweep_table(path, t, Overwrite::refuse), Contains("--force"));
  CHECK(dir.entries() == 1);
}

TEST_CASE("sweep table validation names the problem", "[datasets][sweep]") {
  SweepTable t = example_table();
  CHECK_THROWS_WITH(t.add_column("alpha", "1", {1, 2, 3}), Contains("duplicate column 'alpha'"));
  CHECK_THROWS_WITH(t.add_column("gamma", "1", {1, 2}), Contains("has 2 rows but status has 3"));

  SweepTable bad_unit = example_table();
  bad_unit.columns[2].units = "furlong";
  CHECK_THAT(datasets::validation_errors(bad_unit).at(0), Contains("unknown units 'furlong'"));

  SweepTable nan_converged = example_table();
  nan_converged.columns[1].values[0] = std::nan("");
  CHECK_THAT(datasets::validation_errors(nan_converged).at(0),
             Contains("column 'alpha' row 0 is not finite in a row marked converged"));

  SweepTable no_grid = example_table();
  no_grid.grid.clear();
  test::TempDir dir;
  CHECK_THROWS_WITH(datasets::write_sweep_table(dir / "x.h5", no_grid, Overwrite::refuse),
                    Contains("grid description is empty"));
  CHECK(dir.entries() == 0);
}

TEST_CASE("data-set and sweep files are not mistaken for each other", "[datasets][sweep]") {
  test::TempDir dir;
  datasets::write_data_file(dir / "sets.h5", {test::example_set()}, Overwrite::refuse);
  CHECK_THROWS_WITH(datasets::read_sweep_table(dir / "sets.h5"),
                    Contains("sets.h5") && Contains("expected 'roughsphere-sweep'"));
  datasets::write_sweep_table(dir / "sweep.h5", example_table(), Overwrite::refuse);
  CHECK_THROWS_WITH(datasets::read_data_file(dir / "sweep.h5"),
                    Contains("sweep.h5") && Contains("expected 'roughsphere-datasets'"));
  test::write_text(dir / "junk.h5", std::string(4096, 'x'));
  CHECK_THROWS_WITH(datasets::read_sweep_table(dir / "junk.h5"), Contains("not an HDF5 file"));
}
