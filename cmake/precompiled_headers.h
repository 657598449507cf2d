// The headers of CGAL, Eigen and the standard library that nearly every program of this build
// (tests, examples, the unwrap tool) includes, precompiled once per target (and once for all the
// examples) when MESH_PARAMETERIZATION_PRECOMPILED_HEADERS is on: parsing them is about a third
// of compiling a short program. Only headers from outside the package, which do not change
// while the package is developed, so that the precompiled header is not rebuilt on every edit
// (but for the package's list of named parameters, which CGAL's headers include through the
// package's stand-in for CGAL's list, internal/cgal_parameters).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>
