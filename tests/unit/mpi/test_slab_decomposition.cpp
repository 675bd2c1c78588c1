// The slab split of a decomposed run (no MPI needed): whole cell columns, balanced counts, the
// owner of a position, the distance to a slab across a periodic face, and clear errors.
#include "catch_compat.hpp"

#include <twophase_sph/mpi/slab_decomposition.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace test_slab_decomposition {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
using split = tps::mpi::slab_decomposition<2, double>;

namespace {
/// The message of the std::invalid_argument that f throws ("" if it throws none).
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
tps::neighbours::domain<2, double> box(double lx, double lz, bool periodic_x = false) {
  tps::neighbours::domain<2, double> b;
  b.lo = {0, 0};
  b.hi = {lx, lz};
  b.periodic[0] = periodic_x;
  return b;
}
}  // namespace

TEST_CASE("balanced slabs hold equal counts in whole columns", "[unit][mpi]") {
  // 10 columns of width 0.1 along x (support 0.099: cells are the widest of at least the
  // support that tile the box), counts 1..10: total 55
  const std::vector<long> counts = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const auto s = split::balanced(box(1.0, 0.3), 0.099, -1, 2, counts);
  REQUIRE(s.axis() == 0);  // the longest axis
  REQUIRE(s.columns() == 10);
  // running counts 1 3 6 10 15 21 28 36 ...: half (27.5) is nearest the boundary after column 7 (28)
  CHECK(s.first_column(0) == 0);
  CHECK(s.first_column(1) == 7);
  CHECK(s.first_column(2) == 10);
  const auto v = s.view();
  CHECK(v.owner_of_column(v.column_of(0.05)) == 0);
  CHECK(v.owner_of_column(v.column_of(0.69)) == 0);
  CHECK(v.owner_of_column(v.column_of(0.71)) == 1);
  CHECK(v.owner_of_column(v.column_of(0.999)) == 1);
}

TEST_CASE("every slab gets at least one column, even where there are no particles", "[unit][mpi]") {
  const std::vector<long> counts = {100, 0, 0, 0, 0};
  const auto s = split::balanced(box(0.5, 0.1), 0.099, 0, 4, counts);
  for (int q = 0; q < 4; ++q) CHECK(s.first_column(q + 1) > s.first_column(q));
  CHECK(s.first_column(4) == 5);
}

TEST_CASE("distance to a slab takes the nearer image across a periodic face", "[unit][mpi]") {
  const auto s = split::uniform(box(1.0, 0.3, true), 0.1249, 0, 4);  // 8 columns, slabs of 0.25 m
  const auto v = s.view();
  constexpr double tol = 1e-12;  // a few ulps of the coordinates
  CHECK_THAT(v.distance_to_slab(0.30, 1), tps_test::WithinAbs(0.0, tol));
  CHECK_THAT(v.distance_to_slab(0.55, 1), tps_test::WithinAbs(0.05, tol));
  CHECK_THAT(v.distance_to_slab(0.98, 0), tps_test::WithinAbs(0.02, tol));  // through the face at x = 1 = 0
  const auto near = s.neighbours_of(0, 0.1);
  CHECK(near == std::vector<int>{1, 3});  // slab 3 touches slab 0 across the periodic face
}

TEST_CASE("a split refuses more ranks than columns and a bad axis", "[unit][mpi]") {
  CHECK(message_of([] { split::uniform(box(0.3, 0.1), 0.099, 0, 4); }).find("cannot split axis 0 of 3 cell columns") !=
        std::string::npos);
  CHECK(message_of([] { split::uniform(box(1.0, 0.1), 0.1, 2, 2); }).find("decomposition axis 2") != std::string::npos);
  CHECK(message_of([] { split::uniform(box(1.0, 0.1), 0.1, 0, 0); }).find("at least 1") != std::string::npos);
}

}  // namespace test_slab_decomposition
