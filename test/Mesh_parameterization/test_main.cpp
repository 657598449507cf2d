// The one main() of the test suite; every other test file adds cases to it.
#define BOOST_TEST_MODULE Mesh_parameterization
#include <boost/test/unit_test.hpp>
