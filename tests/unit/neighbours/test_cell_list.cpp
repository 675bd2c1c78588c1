// Tests of neighbours/cell_list.hpp (and cell_list_view.hpp): the neighbour pairs found through
// the cell list on the device system equal the brute-force pair set on random clouds (uniform,
// clustered, on cell faces, with empty cells, periodic wraps) in 2D and 3D; the reorder keeps
// every field with its particle; bad input is refused with a clear message.
//
// Tolerances: none. Brute force and cell list compute r_ab = (x_a − x_b) + shift with the same
// operations, so the pair sets and the r_ab vectors must agree exactly.
#include "catch_compat.hpp"

#include <twophase_sph/core/particle_set.hpp>
#include <twophase_sph/neighbours/cell_list.hpp>

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace test_cell_list {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace nb = twophase_sph::neighbours;

namespace {

using test_fields = tps::field_list<tps::fields::position, tps::fields::velocity, tps::fields::density,
                                    tps::fields::kind, tps::fields::id>;

template <int Dim, class Real, class Order>
struct cfg {
  static constexpr int dim = Dim;
  using real = Real;
  using order = Order;
};

constexpr int kMaxNeighbours = 512;

/// Writes, for each particle a, its neighbour indices and r_ab into fixed-capacity rows.
template <int Dim, class Real>
struct collect_neighbours {
  nb::cell_list_view<Dim, Real> cells;
  int* count;
  int* index;
  Real* r_ab;  // kMaxNeighbours × Dim per particle
  TWOPHASE_SPH_HOST_DEVICE void operator()(int a) const {
    int c = 0;
    cells.for_each_neighbour(cells.position(a), [&](int b, const tps::vec<Dim, Real>& r, Real) {
      if (c < kMaxNeighbours) {
        index[a * kMaxNeighbours + c] = b;
        for (int d = 0; d < Dim; ++d) r_ab[(a * kMaxNeighbours + c) * Dim + d] = r[d];
      }
      ++c;
    });
    count[a] = c;
  }
};

/// An order-sensitive digest of the neighbour sequence of each particle (a running sum whose
/// value changes if two visits swap), visited with an explicit batch size.
template <int Dim, class Real, int Batch>
struct sequence_digest {
  nb::cell_list_view<Dim, Real> cells;
  double* digest;
  int* count;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int a) const {
    double h = 0;
    int c = 0;
    cells.template for_each_neighbour_batched<Batch>(
        cells.position(a), [&](int b, const tps::vec<Dim, Real>& r, Real r2) {
          h = h * 1.000001 + double(b) + 1e-3 * double(r[0]) + 1e-4 * double(r2);
          ++c;
        });
    digest[a] = h;
    count[a] = c;
  }
};

/// The same digest through a plain cell-by-cell loop over all the (2 reach + 1)^Dim cells around
/// x_a's own (the visiting order for_each_candidate documents, without its row trimming), written
/// here independently of cell_list_view.
template <int Dim, class Real>
struct cell_by_cell_digest {
  nb::cell_list_view<Dim, Real> cells;
  double* digest;
  int* count;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int a) const {
    const auto x_a = cells.position(a);
    const auto ca = cells.grid.cell_of(x_a);
    const int width = 2 * cells.grid.reach + 1;
    double h = 0;
    int c = 0;
    int span = 1;
    for (int d = 0; d < Dim; ++d) span *= width;
    for (int k = 0; k < span; ++k) {  // k = (ox + reach) + width (oy + reach) + ...: x fastest
      tps::ivec<Dim> cb;
      Real shift[Dim];
      bool inside = true;
      for (int d = 0, code = k; d < Dim; ++d, code /= width) {
        int i = ca[d] + code % width - cells.grid.reach;
        shift[d] = Real(0);
        if (i < 0 || i >= cells.grid.n[d]) {
          if (!cells.grid.box.periodic[d]) inside = false;
          shift[d] = i < 0 ? cells.grid.box.length(d) : -cells.grid.box.length(d);
          i += i < 0 ? cells.grid.n[d] : -cells.grid.n[d];
        }
        cb[d] = i;
      }
      if (!inside) continue;
      const unsigned cell = cells.grid.linear_index(cb);
      for (std::uint32_t b = cells.cell_begin[cell]; b < cells.cell_end[cell]; ++b) {
        tps::vec<Dim, Real> r;
        for (int d = 0; d < Dim; ++d) r[d] = (x_a[d] - cells.x[d][b]) + shift[d];
        const Real r2 = tps::norm2<Dim, Real>(r);
        if (!(r2 < cells.support2)) continue;
        h = h * 1.000001 + double(b) + 1e-3 * double(r[0]) + 1e-4 * double(r2);
        ++c;
      }
    }
    digest[a] = h;
    count[a] = c;
  }
};

using pair_record = std::tuple<std::uint32_t, std::uint32_t, std::vector<double>>;  // id_a, id_b, r_ab

template <int Dim, class Real>
std::vector<pair_record> brute_force(const std::vector<tps::vec<Dim, Real>>& x, const std::vector<std::uint32_t>& id,
                                     const nb::domain<Dim, Real>& box, Real support) {
  std::vector<pair_record> out;
  const Real s2 = support * support;
  const int n = int(x.size());
  int images = 1;
  for (int d = 0; d < Dim; ++d) images *= 3;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int im = 0; im < images; ++im) {
        tps::vec<Dim, Real> r;
        bool valid = true;
        int code = im;
        for (int d = 0; d < Dim; ++d) {
          const int k = code % 3 - 1;
          code /= 3;
          if (k != 0 && !box.periodic[d]) valid = false;
          const Real shift = k == 0 ? Real(0) : (k > 0 ? box.length(d) : -box.length(d));
          r[d] = (x[a][d] - x[b][d]) + shift;
        }
        if (valid && tps::norm2<Dim, Real>(r) < s2)
          out.emplace_back(id[a], id[b], std::vector<double>(r.data(), r.data() + Dim));
      }
  std::sort(out.begin(), out.end());
  return out;
}

enum class cloud { uniform, clustered, faces, half_empty };

/// Builds a particle set, runs the cell list on the device system, compares with brute force.
template <int Dim, class Real, class Order>
void check_pairs(cloud kind, std::array<bool, 3> periodic, int n, unsigned seed, int cells_per_support) {
  nb::domain<Dim, Real> box;
  for (int d = 0; d < Dim; ++d) {
    box.lo[d] = Real(-0.5);
    box.hi[d] = Real(0.5);
    box.periodic[d] = periodic[d];
  }
  const Real support = Real(0.124);  // 8 cells of exactly 0.125 per axis
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 0.04);
  tps::particle_set<Dim, Real, test_fields, tps::memory::host> host(n);
  std::vector<tps::vec<Dim, Real>> centres(4);
  for (auto& c : centres)
    for (int d = 0; d < Dim; ++d) c[d] = Real(-0.4 + 0.8 * u(rng));
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) {
      double v = 0;
      switch (kind) {
        case cloud::uniform:
          v = -0.5 + u(rng);
          break;
        case cloud::clustered:
          v = std::clamp(double(centres[i % 4][d]) + g(rng), -0.5, 0.5);
          break;
        case cloud::faces:
          v = -0.5 + 0.0625 * std::floor(u(rng) * 17);
          break;  // faces, midpoints, duplicates
        case cloud::half_empty:
          v = d == 0 ? -0.5 + 0.3 * u(rng) : -0.5 + u(rng);
          break;
      }
      if (periodic[d] && kind == cloud::uniform && i % 7 == 0) v += (i % 2 ? 1.0 : -1.0);  // outside: must wrap
      host.template component<tps::fields::position>(d)[i] = Real(v);
    }
    host.template component<tps::fields::id>()[i] = std::uint32_t(i);
  }
  tps::particle_set<Dim, Real, test_fields> particles(host);
  nb::cell_list<Dim, Real, Order> cells;
  cells.cells_per_support(cells_per_support);
  cells.build(particles, box, support);
  REQUIRE(cells.grid().n[0] == 8 * cells_per_support);
  auto view = cells.view(particles);

  thrust::device_vector<int> count(n), index(std::size_t(n) * kMaxNeighbours);
  thrust::device_vector<Real> r_ab(std::size_t(n) * kMaxNeighbours * Dim);
  thrust::for_each(
      thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
      collect_neighbours<Dim, Real>{view, thrust::raw_pointer_cast(count.data()),
                                    thrust::raw_pointer_cast(index.data()), thrust::raw_pointer_cast(r_ab.data())});
  tps::check_device("collect_neighbours");

  const tps::particle_set<Dim, Real, test_fields, tps::memory::host> sorted(particles);
  std::vector<tps::vec<Dim, Real>> x(n);
  std::vector<std::uint32_t> id(n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) x[i][d] = sorted.template component<tps::fields::position>(d)[i];
    id[i] = sorted.template component<tps::fields::id>()[i];
  }
  for (int i = 0; i < n; ++i) REQUIRE(box.contains(x[i]));
  const auto expected = brute_force<Dim, Real>(x, id, box, support);

  thrust::host_vector<int> h_count(count), h_index(index);
  thrust::host_vector<Real> h_r(r_ab);
  std::vector<pair_record> found;
  for (int a = 0; a < n; ++a) {
    REQUIRE(h_count[a] <= kMaxNeighbours);
    for (int c = 0; c < h_count[a]; ++c) {
      const std::size_t k = std::size_t(a) * kMaxNeighbours + c;
      std::vector<double> r(Dim);
      for (int d = 0; d < Dim; ++d) r[d] = double(h_r[k * Dim + d]);
      found.emplace_back(id[a], id[h_index[k]], r);
    }
  }
  std::sort(found.begin(), found.end());
  INFO("pairs: cell list " << found.size() << ", brute force " << expected.size());
  CHECK(found.size() == expected.size());
  CHECK(found == expected);
  CHECK(expected.size() > std::size_t(n));  // more than the self pairs: the test has teeth
}

}  // namespace

TEMPLATE_TEST_CASE("cell list pairs equal brute force", "[neighbours][cell_list]", (cfg<2, double, nb::morton_order>),
                   (cfg<2, double, nb::linear_order>), (cfg<3, double, nb::morton_order>),
                   (cfg<3, double, nb::linear_order>), (cfg<2, float, nb::morton_order>),
                   (cfg<3, float, nb::linear_order>)) {
  constexpr int D = TestType::dim;
  using R = typename TestType::real;
  using O = typename TestType::order;
  const int n = D == 2 ? 700 : 1200;
  struct scenario {
    const char* name;
    cloud kind;
    std::array<bool, 3> periodic;
  };
  const scenario scenarios[] = {
      {"uniform", cloud::uniform, {false, false, false}},
      {"clustered", cloud::clustered, {false, false, false}},
      {"on cell faces, with coincident particles", cloud::faces, {false, false, false}},
      {"empty cells", cloud::half_empty, {false, false, false}},
      {"periodic along x", cloud::uniform, {true, false, false}},
      {"periodic along y", cloud::uniform, {false, true, false}},
      {"periodic along every axis", cloud::uniform, {true, true, true}},
      {"periodic on cell faces", cloud::faces, {true, true, true}},
  };
  for (int k : {1, 2})  // cells per support radius
    for (unsigned i = 0; i < std::size(scenarios); ++i)
      SECTION(std::string(scenarios[i].name) + ", cells per support " + std::to_string(k)) {
        check_pairs<D, R, O>(scenarios[i].kind, scenarios[i].periodic, n, i + 1, k);
      }
}

TEMPLATE_TEST_CASE("batched neighbour visits keep the candidate order exactly", "[neighbours][cell_list]",
                   (cfg<2, double, nb::linear_order>), (cfg<3, float, nb::linear_order>)) {
  // for_each_neighbour collects hits in batches before the pair work runs (cell_list_view.hpp):
  // every batch size must visit the same neighbours in the same order as the plain loop, so the
  // order-sensitive digests are equal bit for bit (no tolerance), periodic images included.
  constexpr int D = TestType::dim;
  using R = typename TestType::real;
  const int n = D == 2 ? 900 : 1500;
  nb::domain<D, R> box;
  for (int d = 0; d < D; ++d) {
    box.lo[d] = R(-0.5);
    box.hi[d] = R(0.5);
    box.periodic[d] = d == 0;
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  tps::particle_set<D, R, test_fields, tps::memory::host> host(n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) host.template component<tps::fields::position>(d)[i] = R(u(rng));
  tps::particle_set<D, R, test_fields> particles(host);
  nb::cell_list<D, R, typename TestType::order> cells;
  cells.build(particles, box, R(0.124));
  const auto view = cells.view(particles);
  auto run = [&](auto batch_tag) {
    constexpr int B = decltype(batch_tag)::value;
    thrust::device_vector<double> digest(n);
    thrust::device_vector<int> count(n);
    thrust::for_each(thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                     sequence_digest<D, R, B>{view, thrust::raw_pointer_cast(digest.data()),
                                              thrust::raw_pointer_cast(count.data())});
    tps::check_device("sequence_digest");
    return std::pair{thrust::host_vector<double>(digest), thrust::host_vector<int>(count)};
  };
  const auto plain = run(std::integral_constant<int, 0>{});
  int total = 0;
  for (int a = 0; a < n; ++a) total += plain.second[a];
  REQUIRE(total > 10 * n);  // enough neighbours for batches to fill and flush many times
  const auto b1 = run(std::integral_constant<int, 1>{});
  const auto b5 = run(std::integral_constant<int, 5>{});
  const auto b8 = run(std::integral_constant<int, 8>{});
  const auto b64 = run(std::integral_constant<int, 64>{});
  for (const auto* other : {&b1, &b5, &b8, &b64}) {
    CHECK(other->second == plain.second);
    CHECK(other->first == plain.first);
  }
}

TEMPLATE_TEST_CASE("trimmed, merged rows visit the neighbours cell by cell, in order", "[neighbours][cell_list]",
                   (cfg<2, double, nb::linear_order>), (cfg<3, float, nb::linear_order>),
                   (cfg<3, double, nb::morton_order>)) {
  // for_each_candidate visits the cells of a row along x that follow each other in memory as one
  // range (visit_tuning's merged_rows, the default): the neighbours and their order must be those of a plain
  // cell-by-cell loop, bit for bit (order-sensitive digests, no tolerance), with empty cells,
  // a periodic x axis (the wrapped cell must stay a range of its own) and Morton order (no merge).
  // It also skips the rows and cells that lie beyond the support (row trimming): that must drop
  // no neighbour, at 1 and 2 cells per support radius.
  constexpr int D = TestType::dim;
  using R = typename TestType::real;
  const int n = D == 2 ? 900 : 1500;
  for (int reach = 1; reach <= 2; ++reach)
    for (bool periodic_x : {false, true}) {
      INFO("periodic x " << periodic_x << ", cells per support " << reach);
      nb::domain<D, R> box;
      for (int d = 0; d < D; ++d) {
        box.lo[d] = R(-0.5);
        box.hi[d] = R(0.5);
        box.periodic[d] = periodic_x && d == 0;
      }
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-0.5, 0.5);
      tps::particle_set<D, R, test_fields, tps::memory::host> host(n);
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d) {
          double v = u(rng);
          if (d == 1 && i % 3 == 0) v = -0.5 + 0.1 * (v + 0.5);  // crowded rows beside empty cells
          if (d == 0 && i % 5 == 0) v = 0.3 + 0.2 * (v + 0.5);
          host.template component<tps::fields::position>(d)[i] = R(v);
        }
      tps::particle_set<D, R, test_fields> particles(host);
      nb::cell_list<D, R, typename TestType::order> cells;
      cells.cells_per_support(reach);
      cells.build(particles, box, R(0.124));
      const auto view = cells.view(particles);
      thrust::device_vector<double> dv(n), dr(n);
      thrust::device_vector<int> cv(n), cr(n);
      thrust::for_each(
          thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
          sequence_digest<D, R, 0>{view, thrust::raw_pointer_cast(dv.data()), thrust::raw_pointer_cast(cv.data())});
      thrust::for_each(
          thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
          cell_by_cell_digest<D, R>{view, thrust::raw_pointer_cast(dr.data()), thrust::raw_pointer_cast(cr.data())});
      tps::check_device("cell_by_cell_digest");
      const thrust::host_vector<int> count_view(cv), count_ref(cr);
      const thrust::host_vector<double> digest_view(dv), digest_ref(dr);
      long total = 0;
      for (int a = 0; a < n; ++a) total += count_ref[a];
      REQUIRE(total > 10 * n);  // the test has teeth: many neighbours across row boundaries
      CHECK(count_view == count_ref);
      CHECK(digest_view == digest_ref);
    }
}

TEMPLATE_TEST_CASE("cell list reorder keeps every field with its particle", "[neighbours][cell_list]",
                   (cfg<2, double, nb::morton_order>), (cfg<3, float, nb::linear_order>)) {
  constexpr int D = TestType::dim;
  using R = typename TestType::real;
  const int n = 5000;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  tps::particle_set<D, R, test_fields, tps::memory::host> host(n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      host.template component<tps::fields::position>(d)[i] = R(u(rng));
      host.template component<tps::fields::velocity>(d)[i] = R(i * 10 + d);
    }
    host.template component<tps::fields::density>()[i] = R(1000 + i);
    host.template component<tps::fields::kind>()[i] = std::uint8_t(i % 2);
    host.template component<tps::fields::id>()[i] = std::uint32_t(i);
  }
  tps::particle_set<D, R, test_fields> particles(host);
  nb::domain<D, R> box;
  nb::cell_list<D, R, typename TestType::order> cells;
  cells.build(particles, box, R(0.05));
  const tps::particle_set<D, R, test_fields, tps::memory::host> sorted(particles);
  std::vector<int> seen(n, 0);
  bool moved = false;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t k = sorted.template component<tps::fields::id>()[i];
    REQUIRE(k < std::uint32_t(n));
    ++seen[k];
    moved = moved || k != std::uint32_t(i);
    for (int d = 0; d < D; ++d) {
      CHECK(sorted.template component<tps::fields::position>(d)[i] ==
            host.template component<tps::fields::position>(d)[k]);
      CHECK(sorted.template component<tps::fields::velocity>(d)[i] == R(k * 10 + d));
    }
    CHECK(sorted.template component<tps::fields::density>()[i] == R(1000 + k));
    CHECK(sorted.template component<tps::fields::kind>()[i] == std::uint8_t(k % 2));
  }
  CHECK(moved);
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  const thrust::host_vector<std::uint32_t> keys(cells.keys());
  CHECK(std::is_sorted(keys.begin(), keys.end()));
}

namespace {
/// An order-sensitive digest of each particle's neighbour sequence by neighbour id (not memory
/// index, so that two memory layouts of the same particles can be compared).
template <int Dim, class Real>
struct id_sequence_digest {
  nb::cell_list_view<Dim, Real> cells;
  const std::uint32_t* id;
  double* digest;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int a) const {
    double h = 0;
    cells.for_each_neighbour(cells.position(a), [&](int b, const tps::vec<Dim, Real>& r, Real) {
      h = h * 1.000001 + double(id[b]) + 1e-3 * double(r[0]);
    });
    digest[id[a]] = h;
  }
};
template <int Dim, class Real, class Set>
thrust::host_vector<double> digests_by_id(const nb::cell_list<Dim, Real>& cells, Set& p) {
  thrust::device_vector<double> digest(std::size_t(p.size()));
  thrust::for_each(thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(p.size()),
                   id_sequence_digest<Dim, Real>{
                       cells.view(p), thrust::raw_pointer_cast(p.template component<tps::fields::id>().data()),
                       thrust::raw_pointer_cast(digest.data())});
  tps::check_device("id_sequence_digest");
  return thrust::host_vector<double>(digest);
}
}  // namespace

TEST_CASE("appending a tail in cells of its own lists neighbours as one build of both does",
          "[neighbours][cell_list]") {
  // A decomposed run builds its owned particles, then appends the ghosts (other ranks' cell
  // columns) with append_sorted: every particle must see the same neighbours in the same
  // order as after one build of owned + ghosts, bit for bit (order-sensitive digests by id).
  using D2 = tps::particle_set<2, double, test_fields, tps::memory::host>;
  nb::domain<2, double> box;
  box.lo = tps::vec<2, double>(-0.5, -0.5);
  box.hi = tps::vec<2, double>(0.5, 0.5);
  box.periodic[0] = true;
  const double support = 0.124;  // 8 columns of 0.125: owned are columns 0-3, the tail 4-7
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  D2 owned_h, tail_h;
  std::vector<int> owned_i, tail_i;
  const int n = 1500;
  D2 all_h(n);
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    all_h.component<tps::fields::position>(0)[i] = (i % 9 == 0) ? x + 1.0 : x;  // some outside: must wrap
    all_h.component<tps::fields::position>(1)[i] = y;
    all_h.component<tps::fields::id>()[i] = std::uint32_t(i);
    (x < 0 ? owned_i : tail_i).push_back(i);
  }
  auto pick = [&](const std::vector<int>& idx) {
    thrust::host_vector<std::uint32_t> k(idx.begin(), idx.end());
    return all_h.select(k);
  };
  for (int k : {1, 2})
    for (bool ties_by_id : {false, true}) {
      INFO("ties by id " << ties_by_id << ", cells per support " << k);
      nb::cell_list<2, double> once, twice;
      once.order_ties_by_id(ties_by_id);
      twice.order_ties_by_id(ties_by_id);
      once.cells_per_support(k);
      twice.cells_per_support(k);
      tps::particle_set<2, double, test_fields> both(pick(owned_i));
      both.append(tps::particle_set<2, double, test_fields>(pick(tail_i)));
      once.build(both, box, support);
      tps::particle_set<2, double, test_fields> owned(pick(owned_i));
      twice.build(owned, box, support);
      twice.append_sorted(owned, tps::particle_set<2, double, test_fields>(pick(tail_i)), box);
      REQUIRE(owned.size() == n);
      const auto a = digests_by_id(once, both), b = digests_by_id(twice, owned);
      int differ = 0;
      for (int i = 0; i < n; ++i) differ += a[std::size_t(i)] != b[std::size_t(i)];
      CHECK(differ == 0);
    }
  SECTION("a tail particle in a cell of the set is refused") {
    nb::cell_list<2, double> cells;
    tps::particle_set<2, double, test_fields> owned(pick(owned_i));
    cells.build(owned, box, support);
    CHECK_THROWS_AS(cells.append_sorted(owned, tps::particle_set<2, double, test_fields>(pick(owned_i)), box),
                    std::logic_error);
  }
}

TEST_CASE("cell list refuses bad input with a clear message", "[neighbours][cell_list]") {
  using fields = tps::field_list<tps::fields::position, tps::fields::id>;
  tps::particle_set<2, double, fields, tps::memory::host> host(3);
  for (int i = 0; i < 3; ++i) {
    host.component<tps::fields::position>(0)[i] = 0.1 * (i + 1);
    host.component<tps::fields::position>(1)[i] = 0.5;
    host.component<tps::fields::id>()[i] = 40u + std::uint32_t(i);
  }
  nb::domain<2, double> box;
  nb::cell_list<2, double> cells;
  auto message_of = [&](auto&& set, const nb::domain<2, double>& b, double support) {
    try {
      tps::particle_set<2, double, fields> p(set);
      cells.build(p, b, support);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  SECTION("a particle outside a wall-bounded domain names the particle and the box") {
    host.component<tps::fields::position>(0)[1] = 1.25;
    const auto m = message_of(host, box, 0.1);
    CHECK(m.find("id 41") != std::string::npos);
    CHECK(m.find("outside the domain") != std::string::npos);
  }
  SECTION("a NaN position is reported as not finite") {
    host.component<tps::fields::position>(1)[2] = std::nan("");
    const auto m = message_of(host, box, 0.1);
    CHECK(m.find("id 42") != std::string::npos);
    CHECK(m.find("not finite") != std::string::npos);
  }
  SECTION("a periodic axis shorter than three support radii") {
    box.periodic[0] = true;
    CHECK(message_of(host, box, 0.4).find("periodic axis 0") != std::string::npos);
  }
  SECTION("cells per support radius other than 1 or 2") {
    std::string m = "no exception";
    try {
      cells.cells_per_support(3);
    } catch (const std::invalid_argument& e) {
      m = e.what();
    }
    CHECK(m.find("is 3; allowed: 1 to 2") != std::string::npos);
    CHECK_THROWS_AS(cells.cells_per_support(0), std::invalid_argument);
  }
  SECTION("a non-positive support radius") {
    CHECK(message_of(host, box, 0.0).find("support radius") != std::string::npos);
  }
  SECTION("an empty domain") {
    box.hi[1] = box.lo[1];
    CHECK(message_of(host, box, 0.1).find("hi > lo") != std::string::npos);
  }
  SECTION("a Morton grid too large for 32-bit keys") {
    nb::domain<2, double> big;
    big.hi = tps::vec<2, double>(1.0, 1.0);
    CHECK(message_of(host, big, 1e-5).find("linear_order") != std::string::npos);
  }
}

TEST_CASE("periodic wrap moves particles into the box", "[neighbours][domain]") {
  nb::domain<3, double> box;
  box.lo = tps::vec<3, double>(-1, 0, 2);
  box.hi = tps::vec<3, double>(1, 1, 3);
  box.periodic[0] = box.periodic[2] = true;
  const auto w = box.wrap(tps::vec<3, double>(2.5, 0.5, -0.25));
  CHECK_THAT(w[0], tps_test::WithinAbs(0.5, 1e-15));
  CHECK(w[1] == 0.5);
  CHECK_THAT(w[2], tps_test::WithinAbs(2.75, 1e-15));
  const auto edge = box.wrap(tps::vec<3, double>(1.0, 0.5, 3.0));  // on hi: maps to lo
  CHECK(edge[0] == -1.0);
  CHECK(edge[2] == 2.0);
  CHECK(box.contains(box.wrap(tps::vec<3, double>(-1e-17, 0.5, 2.5))));
}

}  // namespace test_cell_list
