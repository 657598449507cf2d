# One test executable with many Boost.Test cases: compile time is the budget that matters.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(PNG REQUIRED) # an independent decoder for the PNG files the package writes

set(MESH_PARAMETERIZATION_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/data/meshes"
    CACHE PATH "Folder of the shared test meshes (shared/data/meshes)")

set(MP_TEST_SOURCES test_main.cpp test_border.cpp test_barycentric_map.cpp test_input_checks.cpp
    test_metrics.cpp test_validity.cpp test_free_border.cpp test_io_png.cpp test_io_svg.cpp
    test_unwrap_tool.cpp test_cutting.cpp test_angle_space.cpp test_distortion.cpp
    test_border_barrier.cpp test_vertex_relaxation.cpp test_io_read.cpp test_solvers.cpp
    test_degenerate.cpp test_segmentation.cpp test_chart_strategies.cpp test_iso_charts.cpp test_packing.cpp
    test_atlas.cpp test_sphere.cpp test_constraints.cpp test_spectral.cpp
    test_boundary_first_flattening.cpp test_base_complex.cpp
    test_bounded_distortion.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_genericity.cpp)
  list(APPEND MP_TEST_SOURCES test_genericity.cpp)
endif()
add_executable(mesh_parameterization_tests ${MP_TEST_SOURCES})
target_link_libraries(mesh_parameterization_tests PRIVATE CGAL::Mesh_parameterization
                      Boost::unit_test_framework PNG::PNG)
mp_precompile_headers(mesh_parameterization_tests EXTRA <boost/test/unit_test.hpp>)
mp_check_optimization(mesh_parameterization_tests 1)
# test_main.cpp defines BOOST_TEST_MODULE before it includes Boost.Test, which then writes main()
set_source_files_properties(test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# the end-to-end tests of the unwrap tool run it
add_dependencies(mesh_parameterization_tests unwrap)
# CGAL_EIGEN3_ENABLED: the tests compare with CGAL's own Surface_mesh_parameterization
target_compile_definitions(mesh_parameterization_tests PRIVATE BOOST_TEST_DYN_LINK CGAL_EIGEN3_ENABLED
  MP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}"
  MP_UNWRAP_TOOL="$<TARGET_FILE:unwrap>"
  MP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_outputs")
if(MP_HAS_OPENMESH)
  target_link_libraries(mesh_parameterization_tests PRIVATE OpenMeshCore)
  target_compile_definitions(mesh_parameterization_tests PRIVATE MP_TEST_WITH_OPENMESH)
endif()
# The suites that take longest run as ctest cases of their own, in parallel (ctest -j); one
# more case runs all the others. A case that checks no assertion fails (Boost.Test says so on a
# line of its own), and the cases skipped for want of the shared mesh set are listed by name.
set(MP_SUITES_ALONE unwrap_tool angle_space distortion_energies free_border vertex_relaxation atlas
    cutting barycentric_map validity)
set(MP_OTHER_SUITES "")
foreach(suite ${MP_SUITES_ALONE})
  add_test(NAME mesh_parameterization_tests.${suite}
           COMMAND mesh_parameterization_tests --run_test=${suite} --log_level=message)
  list(APPEND MP_OTHER_SUITES "--run_test=!${suite}")
endforeach()
add_test(NAME mesh_parameterization_tests.others
         COMMAND mesh_parameterization_tests ${MP_OTHER_SUITES} --log_level=message)
foreach(suite ${MP_SUITES_ALONE} others)
  set_tests_properties(mesh_parameterization_tests.${suite} PROPERTIES
                       FAIL_REGULAR_EXPRESSION "did not check any assertions")
endforeach()

# A wrong `energy` of minimize_distortion() stops the compilation with a message that says what
# is wrong: these cases build a program that must not compile and pass when the compiler prints
# the message (the targets are built by nothing else).
foreach(case not_a_model positional)
  add_executable(compile_fail_energy_${case} EXCLUDE_FROM_ALL compile_fail_energy.cpp)
  target_link_libraries(compile_fail_energy_${case} PRIVATE CGAL::Mesh_parameterization)
  add_test(NAME compile_fail_energy_${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_energy_${case})
endforeach()
target_compile_definitions(compile_fail_energy_positional PRIVATE MP_POSITIONAL_ENERGY)
set_tests_properties(compile_fail_energy_not_a_model PROPERTIES
                     PASS_REGULAR_EXPRESSION "must be a model of Distortion_energy")
set_tests_properties(compile_fail_energy_positional PROPERTIES
                     PASS_REGULAR_EXPRESSION "the energy is the named parameter `energy`")

# The package config: a separate project finds the installed package and links it.
add_test(NAME downstream_install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME downstream_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/downstream -B ${CMAKE_CURRENT_BINARY_DIR}/downstream
          -DCMAKE_PREFIX_PATH=${CMAKE_CURRENT_BINARY_DIR}/install -DCMAKE_BUILD_TYPE=Release
          "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" # the config is what is tested, not the optimizer
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME downstream_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR}/downstream)
add_test(NAME downstream_run
  COMMAND ${CMAKE_CURRENT_BINARY_DIR}/downstream/downstream_app ${PROJECT_SOURCE_DIR}/data/nefertiti.off)
set_tests_properties(downstream_configure PROPERTIES DEPENDS downstream_install)
set_tests_properties(downstream_build PROPERTIES DEPENDS downstream_configure)
set_tests_properties(downstream_run PROPERTIES DEPENDS downstream_build)

# The mesh readers under AddressSanitizer and UndefinedBehaviorSanitizer over generated malformed
# files (fuzz/fuzz_readers.cpp): only the readers' headers, no method, to keep its compile short.
# GCC brings the sanitizer runtimes (libasan, libubsan); without them the case is not built.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined")
check_cxx_source_compiles("int main() { return 0; }" MP_HAS_ADDRESS_UNDEFINED_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(MP_HAS_ADDRESS_UNDEFINED_SANITIZERS)
  add_executable(fuzz_readers fuzz/fuzz_readers.cpp)
  target_include_directories(fuzz_readers PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(fuzz_readers PRIVATE CGAL::CGAL)
  target_compile_options(fuzz_readers PRIVATE -O1 -g -fno-omit-frame-pointer
                         -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_readers PRIVATE -fsanitize=address,undefined)
  add_test(NAME fuzz_readers COMMAND fuzz_readers ${CMAKE_CURRENT_BINARY_DIR}/fuzz_files 100)
  set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 900
    ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0:halt_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
else()
  message(STATUS "fuzz_readers not built: the compiler cannot link -fsanitize=address,undefined")
endif()
