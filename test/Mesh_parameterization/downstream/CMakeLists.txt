# A separate project that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.20)
project(downstream_app LANGUAGES CXX)
find_package(CGAL_Mesh_parameterization 0.1 REQUIRED)
add_executable(downstream_app main.cpp)
target_link_libraries(downstream_app PRIVATE CGAL::Mesh_parameterization)
