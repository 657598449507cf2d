// The border barrier of the free-border optimizer: its energy against a brute-force sum, its
// gradient against finite differences, its Gauss-Newton blocks against an independent
// computation, and max_step() on analytic motions and on random star polygons, whose
// simplicity before the returned step is checked with exact predicates.
#include <CGAL/Mesh_parameterization/free_border/internal/border_barrier.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Eigenvalues>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace {

using Barrier = CGAL::Mesh_parameterization::internal::Border_barrier;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Loops = std::vector<std::vector<int>>;

K::Point_2 point(const Eigen::VectorXd& x, int k) { return K::Point_2(x[2 * k], x[2 * k + 1]); }

double phi(double d, double eps) { return d < eps ? (eps / d - 1) * (eps / d - 1) : 0.; }

// Distance from vertex p to segment ab, through CGAL (not the barrier's formulas).
double pair_distance(const Eigen::VectorXd& x, int p, int a, int b)
{
  return std::sqrt(CGAL::squared_distance(point(x, p), K::Segment_2(point(x, a), point(x, b))));
}

// Parameter of the projection of p on the line ab.
double pair_parameter(const Eigen::VectorXd& x, int p, int a, int b)
{
  const Eigen::Vector2d e = x.segment<2>(2 * b) - x.segment<2>(2 * a), w = x.segment<2>(2 * p) - x.segment<2>(2 * a);
  return w.dot(e) / e.squaredNorm();
}

struct Pair { int p, a, b; };

// Every (vertex, segment neither incident nor next to it) pair of the loops: the pairs of the
// barrier energy; with `next_too`, the pairs of a vertex and the segments next to it too (those
// of max_step()).
std::vector<Pair> all_pairs(const Loops& loops, bool next_too = false)
{
  std::vector<int> vs;
  std::set<std::pair<int, int>> edges;
  for(const auto& l : loops) {
    vs.insert(vs.end(), l.begin(), l.end());
    for(std::size_t i = 0; i < l.size(); ++i) {
      edges.insert({l[i], l[(i + 1) % l.size()]});
      edges.insert({l[(i + 1) % l.size()], l[i]});
    }
  }
  std::vector<Pair> out;
  for(const auto& l : loops)
    for(std::size_t i = 0; i < l.size(); ++i) {
      const int a = l[i], b = l[(i + 1) % l.size()];
      for(int p : vs)
        if(p != a && p != b && (next_too || (!edges.count({p, a}) && !edges.count({p, b})))) out.push_back({p, a, b});
    }
  return out;
}

double brute_force_value(const Eigen::VectorXd& x, const Loops& loops, double eps, double weight)
{
  double sum = 0;
  for(const Pair& q : all_pairs(loops)) {
    const double d = pair_distance(x, q.p, q.a, q.b);
    if(d == 0) return std::numeric_limits<double>::infinity();
    sum += phi(d, eps);
  }
  return weight * sum;
}

// Random small loops (triangles and quadrilaterals of size ~0.3 in the unit square) with
// eps = 0.25, kept when some pair is within eps of a segment's interior and some of a segment's
// endpoint, and no pair is closer than 0.2 eps (finite differences of a stiff barrier are poor).
// Vertex 0 is not on the border: its gradient must stay zero.
struct Config
{
  Loops loops;
  Eigen::VectorXd x;
  double eps = 0.25;
};

Config random_config(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  for(;;) {
    Config c;
    const int nloops = 2 + int(rng() % 3);
    std::vector<double> coords = {0.5, 0.5};
    int next = 1;
    for(int l = 0; l < nloops; ++l) {
      const int m = 3 + int(rng() % 2);
      const double cx = u(rng), cy = u(rng);
      std::vector<int> loop;
      for(int j = 0; j < m; ++j) {
        const double angle = 6.283185307179586 * (j + 0.8 * u(rng)) / m, r = 0.1 + 0.25 * u(rng);
        coords.push_back(cx + r * std::cos(angle));
        coords.push_back(cy + r * std::sin(angle));
        loop.push_back(next++);
      }
      c.loops.push_back(loop);
    }
    c.x = Eigen::Map<Eigen::VectorXd>(coords.data(), Eigen::Index(coords.size()));
    int interior = 0, endpoint = 0;
    bool ok = true;
    for(const Pair& q : all_pairs(c.loops)) {
      const double d = pair_distance(c.x, q.p, q.a, q.b);
      if(d < 0.2 * c.eps) ok = false;
      if(d >= c.eps) continue;
      const double t = pair_parameter(c.x, q.p, q.a, q.b);
      (t > 0 && t < 1 ? interior : endpoint) += 1;
    }
    if(ok && interior > 0 && endpoint > 0) return c;
  }
}

// A star polygon around the origin: angles sorted with gaps below pi, radii in [r0, r1].
std::vector<double> star_polygon(std::mt19937& rng, int n, double r0, double r1)
{
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for(;;) {
    for(auto& a : angles) a = 6.283185307179586 * u(rng);
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 6.283185307179586 - angles.back();
    for(int i = 1; i < n; ++i) gap = std::max(gap, angles[std::size_t(i)] - angles[std::size_t(i) - 1]);
    if(gap < 3.0 && std::adjacent_find(angles.begin(), angles.end()) == angles.end()) break;
  }
  std::vector<double> xy;
  for(double a : angles) {
    const double r = r0 + (r1 - r0) * u(rng);
    xy.push_back(r * std::cos(a));
    xy.push_back(r * std::sin(a));
  }
  return xy;
}

// No two segments of the loops meet, but adjacent ones at their common vertex: the non-adjacent
// pairs must not intersect, and the far end of one of two adjacent segments must not be on the
// other (exact predicates).
bool loops_are_simple(const Eigen::VectorXd& x, const Loops& loops)
{
  struct Seg { int a, b; K::Segment_2 s; };
  std::vector<Seg> segs;
  for(const auto& l : loops)
    for(std::size_t i = 0; i < l.size(); ++i) {
      const int a = l[i], b = l[(i + 1) % l.size()];
      segs.push_back({a, b, K::Segment_2(point(x, a), point(x, b))});
    }
  for(std::size_t i = 0; i < segs.size(); ++i)
    for(std::size_t j = i + 1; j < segs.size(); ++j) {
      const Seg &s = segs[i], &t = segs[j];
      const bool adjacent = s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b;
      if(!adjacent) {
        if(CGAL::do_intersect(s.s, t.s)) return false;
        continue;
      }
      for(int v : {t.a, t.b})
        if(v != s.a && v != s.b && s.s.has_on(point(x, v))) return false;
      for(int v : {s.a, s.b})
        if(v != t.a && v != t.b && t.s.has_on(point(x, v))) return false;
    }
  return true;
}

Eigen::VectorXd vec(std::initializer_list<double> v)
{
  Eigen::VectorXd x(Eigen::Index(v.size()));
  Eigen::Index i = 0;
  for(double c : v) x[i++] = c;
  return x;
}

// A fixed triangle (0, 1, 2) with the segment 0 -> 1 from (0, 0) to (1, 0) and vertex 2 far
// below, and a fixed thin spike (3, 4, 5) whose tip 3 at (px, py) moves by (dx, dy): the other
// vertices of the spike are far above, so that only the tip can meet the segment.
struct Tip_and_segment
{
  Loops loops = {{0, 1, 2}, {3, 4, 5}};
  Eigen::VectorXd x, d;
  Tip_and_segment(double px, double py, double dx, double dy)
  {
    x = vec({0, 0, 1, 0, 0.5, -5, px, py, px + 0.01, 10, px - 0.01, 10});
    d = Eigen::VectorXd::Zero(12);
    d[6] = dx;
    d[7] = dy;
  }
  double max_step(double t_upper) const
  {
    Barrier bb;
    bb.init(loops, 0.1, 1.);
    return bb.max_step(x, d, t_upper);
  }
};

} // namespace

BOOST_AUTO_TEST_SUITE(border_barrier)

BOOST_AUTO_TEST_CASE(gradient_matches_finite_differences)
{
  std::mt19937 rng(7);
  for(int trial = 0; trial < 40; ++trial) {
    const Config c = random_config(rng);
    Barrier bb;
    bb.init(c.loops, c.eps, 1.7);
    const Eigen::Index n = c.x.size() / 2;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
    std::vector<Eigen::Matrix2d> blocks(std::size_t(n), Eigen::Matrix2d::Zero());
    bb.add_gradient_and_hessian(c.x, g, blocks);
    Eigen::VectorXd fd(2 * n);
    const double h = 1e-6;
    for(Eigen::Index i = 0; i < 2 * n; ++i) {
      Eigen::VectorXd xp = c.x, xm = c.x;
      xp[i] += h;
      xm[i] -= h;
      fd[i] = (bb.value(xp) - bb.value(xm)) / (2 * h);
    }
    BOOST_TEST(g.norm() > 0);
    BOOST_TEST((g - fd).lpNorm<Eigen::Infinity>() < 1e-5 * g.lpNorm<Eigen::Infinity>());
    BOOST_TEST(g.segment<2>(0).norm() == 0.); // vertex 0 is not on the border
  }
}

BOOST_AUTO_TEST_CASE(blocks_are_gauss_newton_and_psd)
{
  // each block against sum phi''(d) grad_k d grad_k d^T over the pairs involving vertex k, with
  // d from CGAL's squared distance, grad_k d by finite differences, phi'' by finite differences
  std::mt19937 rng(11);
  for(int trial = 0; trial < 20; ++trial) {
    const Config c = random_config(rng);
    const double weight = 0.6;
    Barrier bb;
    bb.init(c.loops, c.eps, weight);
    const Eigen::Index n = c.x.size() / 2;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
    std::vector<Eigen::Matrix2d> blocks(std::size_t(n), Eigen::Matrix2d::Zero());
    bb.add_gradient_and_hessian(c.x, g, blocks);
    std::vector<Eigen::Matrix2d> expected(std::size_t(n), Eigen::Matrix2d::Zero());
    for(const Pair& q : all_pairs(c.loops)) {
      const double d = pair_distance(c.x, q.p, q.a, q.b);
      if(d >= c.eps) continue;
      const double hd = 1e-4 * d;
      const double phi2 = (phi(d + hd, c.eps) - 2 * phi(d, c.eps) + phi(d - hd, c.eps)) / (hd * hd);
      for(int k : {q.p, q.a, q.b}) {
        Eigen::Vector2d grad;
        for(int j = 0; j < 2; ++j) {
          Eigen::VectorXd xp = c.x, xm = c.x;
          xp[2 * k + j] += 1e-7;
          xm[2 * k + j] -= 1e-7;
          grad[j] = (pair_distance(xp, q.p, q.a, q.b) - pair_distance(xm, q.p, q.a, q.b)) / 2e-7;
        }
        expected[std::size_t(k)] += weight * phi2 * grad * grad.transpose();
      }
    }
    for(Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Matrix2d& B = blocks[std::size_t(k)];
      BOOST_TEST((B - B.transpose()).norm() <= 1e-12 * B.norm());
      const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(B).eigenvalues();
      BOOST_TEST(ev.minCoeff() >= -1e-12 * B.norm());
      BOOST_TEST((B - expected[std::size_t(k)]).norm() <= 1e-5 * (1 + expected[std::size_t(k)].norm()));
    }
  }
}

BOOST_AUTO_TEST_CASE(single_pair_block)
{
  // the loop (a, b, c, p, e): a long segment ab and p near its middle, not next to it; the
  // other pairs are farther than epsilon or next to each other
  const double eps = 0.5, weight = 2.;
  const Eigen::VectorXd x = vec({0, 0, 4, 0, 1.3, 0.2, 4, 3, 0, 3});
  Barrier bb;
  bb.init({{0, 1, 3, 2, 4}}, eps, weight);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(10);
  std::vector<Eigen::Matrix2d> blocks(5, Eigen::Matrix2d::Zero());
  const double v = bb.add_gradient_and_hessian(x, g, blocks);
  BOOST_TEST(v == weight * phi(0.2, eps), boost::test_tools::tolerance(1e-14));
  // only p moves: d(p) = p_y, grad d = (0, 1), phi''(d) = 2 eps (3 eps - 2 d) / d^4
  const double d = 0.2, phi2 = 2 * eps * (3 * eps - 2 * d) / std::pow(d, 4);
  Eigen::Matrix2d expected;
  expected << 0, 0, 0, weight * phi2;
  BOOST_TEST((blocks[2] - expected).norm() <= 1e-12 * expected.norm());
  // gradient in p: phi'(d) (0, 1); in a and b, -(1 - t) and -t of it, t = 1.3 / 4
  const double phi1 = -2 * eps * (eps - d) / std::pow(d, 3);
  BOOST_TEST(std::abs(g[5] - weight * phi1) <= 1e-12 * std::abs(weight * phi1));
  BOOST_TEST(std::abs(g[1] + (1 - 0.325) * weight * phi1) <= 1e-12 * std::abs(weight * phi1));
  BOOST_TEST(std::abs(g[3] + 0.325 * weight * phi1) <= 1e-12 * std::abs(weight * phi1));
  BOOST_TEST(g[0] == 0.);
  BOOST_TEST(g[2] == 0.);
  BOOST_TEST(g[4] == 0.);
  BOOST_TEST(g.tail<4>().norm() == 0.);
}

BOOST_AUTO_TEST_CASE(value_consistency)
{
  std::mt19937 rng(3);
  for(int trial = 0; trial < 30; ++trial) {
    const Config c = random_config(rng);
    Barrier bb;
    bb.init(c.loops, c.eps, 1.3);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(c.x.size());
    std::vector<Eigen::Matrix2d> blocks(std::size_t(c.x.size() / 2), Eigen::Matrix2d::Zero());
    const double v = bb.value(c.x);
    BOOST_TEST(v == bb.add_gradient_and_hessian(c.x, g, blocks)); // bit for bit
    BOOST_TEST(v == brute_force_value(c.x, c.loops, c.eps, 1.3), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(v > 0);
  }
  // a unit square and a far triangle, eps below every distance: 0, and nothing added
  {
    const Eigen::VectorXd x = vec({0, 0, 1, 0, 1, 1, 0, 1, 3, 0, 4, 0, 3.5, 1});
    Barrier bb;
    bb.init({{0, 1, 2, 3}, {4, 5, 6}}, 0.3, 5.);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(14);
    std::vector<Eigen::Matrix2d> blocks(7, Eigen::Matrix2d::Zero());
    BOOST_TEST(bb.value(x) == 0.);
    BOOST_TEST(bb.add_gradient_and_hessian(x, g, blocks) == 0.);
    BOOST_TEST(g.norm() == 0.);
    for(const auto& B : blocks) BOOST_TEST(B.norm() == 0.);
  }
  // vertex 4 exactly on the segment 0 -> 1
  {
    const Eigen::VectorXd x = vec({0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0, 0.6, -1, 0.4, -1});
    Barrier bb;
    bb.init({{0, 1, 2, 3}, {4, 5, 6}}, 0.3, 1.);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(14);
    std::vector<Eigen::Matrix2d> blocks(7, Eigen::Matrix2d::Zero());
    BOOST_TEST(bb.value(x) == std::numeric_limits<double>::infinity());
    BOOST_TEST(bb.add_gradient_and_hessian(x, g, blocks) == std::numeric_limits<double>::infinity());
  }
}

BOOST_AUTO_TEST_CASE(max_step_analytic)
{
  // straight through the fixed segment at x = 0.3: y = 1 - 2t = 0 at t = 0.5
  BOOST_TEST(Tip_and_segment(0.3, 1, 0, -2).max_step(1.) == 0.5, boost::test_tools::tolerance(1e-14));
  // t_upper before the crossing
  BOOST_TEST(Tip_and_segment(0.3, 1, 0, -2).max_step(0.4) == 0.4);
  // parallel to the segment, 0.1 above it: no contact
  BOOST_TEST(Tip_and_segment(-1, 0.1, 3, 0).max_step(1.) == 1.);
  // through the line of the segment beyond its end b = (1, 0): no contact
  BOOST_TEST(Tip_and_segment(1.5, 1, 0, -2).max_step(1.) == 1.);
  BOOST_TEST(Tip_and_segment(-0.5, 1, 0, -2).max_step(1.) == 1.);
  // through the end b itself, and obliquely through the interior
  BOOST_TEST(Tip_and_segment(1, 1, 0, -2).max_step(1.) == 0.5, boost::test_tools::tolerance(1e-14));
  // a segment whose line sweeps over a fixed tip, so that the pair is really tested (the swept
  // box of the segment covers the tip): a = (0, 0) fixed, b(t) = (1 - t, t); the line is
  // y = x at t = 0.5, when b = (0.5, 0.5). A tip at (0.6, 0.6) is beyond b: no contact; one at
  // (0.4, 0.4) is on the segment then
  for(double q : {0.6, 0.4}) {
    Tip_and_segment c(q, q, 0, 0);
    c.d[2] = -1;
    c.d[3] = 1;
    BOOST_TEST(c.max_step(1.) == (q == 0.6 ? 1. : 0.5), boost::test_tools::tolerance(1e-14));
  }
  BOOST_TEST(Tip_and_segment(0.9, 0.5, -0.8, -2).max_step(1.) == 0.25, boost::test_tools::tolerance(1e-14));
  // a vertex already on the segment
  BOOST_TEST(Tip_and_segment(0.5, 0, 0, 1).max_step(1.) == 0.);

  // a rotating and stretching segment sweeping over a fixed point p = (0.4, 0.1):
  // a(t) = (0.2 t, -0.4 t), b(t) = (1 - 0.6 t, t), cross(b - a, p - a) = 0.1 - 0.24 t - 0.04 t^2,
  // first root t = sqrt(11.5) - 3, where p is at parameter ~0.41 of the segment
  {
    Tip_and_segment c(0.4, 0.1, 0, 0);
    c.d.head<4>() << 0.2, -0.4, -0.6, 1.0;
    BOOST_TEST(c.max_step(1.) == std::sqrt(11.5) - 3, boost::test_tools::tolerance(1e-13));
    BOOST_TEST(c.max_step(0.3) == 0.3);
  }
  // the same in a rotated, shifted and scaled frame
  {
    Tip_and_segment c(0.4, 0.1, 0, 0);
    c.d.head<4>() << 0.2, -0.4, -0.6, 1.0;
    const double ca = std::cos(0.7), sa = std::sin(0.7);
    for(int k = 0; k < 6; ++k) {
      const double x0 = c.x[2 * k], y0 = c.x[2 * k + 1], dx = c.d[2 * k], dy = c.d[2 * k + 1];
      c.x[2 * k] = 3 * (ca * x0 - sa * y0) + 10;
      c.x[2 * k + 1] = 3 * (sa * x0 + ca * y0) - 7;
      c.d[2 * k] = 3 * (ca * dx - sa * dy);
      c.d[2 * k + 1] = 3 * (sa * dx + ca * dy);
    }
    BOOST_TEST(c.max_step(1.) == std::sqrt(11.5) - 3, boost::test_tools::tolerance(1e-12));
  }
  // collinear motions: on the straight side 0 -> 1 -> 2 -> 3 of a square, vertex 1 slides
  // along the side onto vertex 2, reached at t = 0.5; every pair that sees it (1 with the
  // segment 2 -> 3, 2 with the segment 0 -> 1) stays collinear all along
  {
    Barrier bb;
    bb.init({{0, 1, 2, 3, 4, 5}}, 0.1, 1.);
    const Eigen::VectorXd x = vec({0, 0, 1, 0, 2, 0, 3, 0, 3, 3, 0, 3});
    Eigen::VectorXd d = Eigen::VectorXd::Zero(12);
    d[2] = 2;
    BOOST_TEST(bb.max_step(x, d, 1.) == 0.5, boost::test_tools::tolerance(1e-14));
  }
  // adjacent segments: in the loop (0, 1, 2, 3), vertex 3 folding onto the segment 0 -> 1
  {
    Barrier bb;
    bb.init({{0, 1, 2, 3}}, 0.1, 1.);
    const Eigen::VectorXd x = vec({0, 0, 2, 0, 2, 2, 0.5, 1});
    Eigen::VectorXd d = Eigen::VectorXd::Zero(8);
    d[7] = -4; // 3 moves down to y = 0 at t = 0.25
    BOOST_TEST(bb.max_step(x, d, 1.) == 0.25, boost::test_tools::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(max_step_keeps_star_polygons_simple)
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> normal(0, 1);
  int stopped = 0, free = 0;
  for(int trial = 0; trial < 200; ++trial) {
    // a star polygon, and in one trial out of two a star hole inside it (clockwise)
    const int n = 20 + int(rng() % 41);
    std::vector<double> xy = star_polygon(rng, n, 0.5, 1.5);
    Loops loops(1);
    for(int i = 0; i < n; ++i) loops[0].push_back(i);
    if(trial % 2 == 1) {
      const int m = 20 + int(rng() % 21);
      const std::vector<double> hole = star_polygon(rng, m, 0.1, 0.45);
      loops.emplace_back();
      for(int i = m - 1; i >= 0; --i) loops[1].push_back(n + i);
      xy.insert(xy.end(), hole.begin(), hole.end());
    }
    const Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(xy.data(), Eigen::Index(xy.size()));
    BOOST_REQUIRE(loops_are_simple(x, loops));
    // a random field: noise of amplitude 0.002 to 2 plus a random linear map (rotation, shear)
    const double amplitude = 0.002 * std::pow(1000., u(rng));
    const double rot = normal(rng), shear = 0.5 * normal(rng);
    Eigen::VectorXd d(x.size());
    for(Eigen::Index k = 0; k < x.size() / 2; ++k) {
      d[2 * k] = amplitude * normal(rng) - rot * x[2 * k + 1] + shear * x[2 * k];
      d[2 * k + 1] = amplitude * normal(rng) + rot * x[2 * k];
    }
    Barrier bb;
    bb.init(loops, 0.05, 1.);
    const double t = bb.max_step(x, d, 1.);
    BOOST_TEST((t > 0 && t <= 1));
    BOOST_TEST(loops_are_simple(Eigen::VectorXd(x + 0.999 * t * d), loops));
    BOOST_TEST(loops_are_simple(Eigen::VectorXd(x + 0.5 * t * d), loops));
    if(t < 1) {
      // t is a contact: some vertex is on a segment not incident to it, up to round-off
      ++stopped;
      const Eigen::VectorXd xt = x + t * d;
      double closest = std::numeric_limits<double>::infinity(), size = 0;
      for(const Pair& q : all_pairs(loops, true)) closest = std::min(closest, pair_distance(xt, q.p, q.a, q.b));
      for(Eigen::Index k = 0; k < xt.size(); ++k) size = std::max(size, std::abs(xt[k]));
      BOOST_TEST(closest < 1e-9 * size);
    } else {
      ++free;
    }
  }
  // the fields are large enough to stop many steps, small enough to leave some free
  BOOST_TEST(stopped >= 40);
  BOOST_TEST(free >= 20);
}

BOOST_AUTO_TEST_SUITE_END()
