// The one main() of the test suite; every other test file adds cases to it.
#define BOOST_TEST_MODULE Mesh_parameterization
#include <boost/test/unit_test.hpp>
#include <boost/test/results_collector.hpp>
#include <boost/test/tree/traverse.hpp>
#include <boost/test/tree/visitor.hpp>

#include "test_utils.h"

#include <iostream>
#include <string>
#include <vector>

mp_test::Mesh mp_test::read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m)) m.clear();
  return m;
}

namespace {

namespace ut = boost::unit_test;

// The cases of this run that were skipped (a precondition failed: the shared mesh set is
// absent), by name, so that a skipped case is never taken for a pass. (A case that checks no
// assertion makes Boost.Test print "did not check any assertions"; ctest fails on that line.)
struct Skipped_cases : ut::test_tree_visitor
{
  std::vector<std::string> names;
  void visit(const ut::test_case& tc) override
  {
    if(tc.is_enabled() && ut::results_collector.results(tc.p_id).p_skipped) names.push_back(tc.full_name());
  }
};

struct Report_skipped_cases
{
  void setup() {}
  void teardown()
  {
    Skipped_cases skipped;
    ut::traverse_test_tree(ut::framework::master_test_suite(), skipped, true);
    for(const auto& name : skipped.names) std::cout << "skipped: " << name << '\n';
  }
};

} // namespace

BOOST_TEST_GLOBAL_FIXTURE(Report_skipped_cases);
