# One short program per weight family and border shape, per free-border and angle-space
# method, one for the judges (metrics, validity), one for the files and pictures of a uv map,
# one for cutting a closed mesh into a disk (a Seam_mesh), one for segmenting a mesh into charts,
# one for the chart strategies, one for packing charts, one for a texture atlas, one for a
# spherical map, one for positional constraints, one for boundary first flattening. Each is
# built and run by ctest. The unwrap command-line tool is in tools/unwrap.
set(MP_EXAMPLES tutte_circle chord_square harmonic_circle wachspress_projected mean_value_polygon
    shape_preserving_square_corners judge_uv_map lscm_free_border discrete_conformal_free_border
    uv_map_pictures abf_plus_plus abf minimize_distortion cut_closed_mesh segment_into_charts
    chart_strategies pack_charts compute_atlas spherical_map lscm_constraints boundary_first_flattening)
foreach(example ${MP_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Mesh_parameterization)
  target_compile_definitions(${example} PRIVATE MP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_test(NAME example_${example} COMMAND ${example})
  # the examples have the same compile options: one precompiled header for all
  if(example STREQUAL tutte_circle)
    mp_precompile_headers(${example})
  else()
    mp_precompile_headers(${example} REUSE_FROM tutte_circle)
  endif()
endforeach()

