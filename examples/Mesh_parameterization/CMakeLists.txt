# One short program per method or family of methods (weights and border shapes, free-border and
# angle-space methods, cuts and hidden seams, segmentation and chart strategies, packing and
# atlases, spherical maps, constraints, homology and eigenfunctions), one for the judges and one
# for the files and pictures of a uv map. Each is built and run by ctest. The unwrap
# command-line tool is in tools/unwrap.
set(MP_EXAMPLES tutte_circle chord_square harmonic_circle wachspress_projected mean_value_polygon
    shape_preserving_square_corners judge_uv_map lscm_free_border discrete_conformal_free_border
    uv_map_pictures abf_plus_plus abf circle_patterns minimize_distortion cut_closed_mesh segment_into_charts
    chart_strategies pack_charts compute_atlas spherical_map lscm_constraints hidden_seams homology_basis
    laplace_beltrami_eigenfunctions boundary_first_flattening bff_cones abf_cones maps_base_complex
    bounded_distortion_charts global_conformal_map)
foreach(example ${MP_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Mesh_parameterization)
  target_compile_definitions(${example} PRIVATE MP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_test(NAME example_${example} COMMAND ${example})
  mp_check_optimization(${example} 1)
  # the examples have the same compile options: one precompiled header for all
  if(example STREQUAL tutte_circle)
    mp_precompile_headers(${example})
  else()
    mp_precompile_headers(${example} REUSE_FROM tutte_circle)
  endif()
endforeach()

