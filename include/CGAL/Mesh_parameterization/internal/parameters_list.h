// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The named parameters of CGAL Mesh Parameterization, written once. Like CGAL's own list
// (CGAL/STL_Extension/internal/parameters_interface.h), this file has no include guard: it is
// read several times with different definitions of CGAL_add_named_parameter(tag type, tag value,
// function name), which make the tags, the member functions that chain the parameters and the
// free functions that start a chain. What each parameter means: parameters.h.

CGAL_add_named_parameter(weights_t, weights, weights)
CGAL_add_named_parameter(border_shape_t, border_shape, border_shape)
CGAL_add_named_parameter(border_distribution_t, border_distribution, border_distribution)
CGAL_add_named_parameter(corners_t, corners, corners)
CGAL_add_named_parameter(border_halfedge_t, border_halfedge, border_halfedge)
CGAL_add_named_parameter(solver_t, solver, solver)
CGAL_add_named_parameter(check_validity_t, check_validity, check_validity)
CGAL_add_named_parameter(face_distortion_map_t, face_distortion_map, face_distortion_map)
CGAL_add_named_parameter(normalize_uv_area_t, normalize_uv_area, normalize_uv_area)
CGAL_add_named_parameter(histogram_bins_t, histogram_bins, histogram_bins)
CGAL_add_named_parameter(uv_orientation_t, uv_orientation, uv_orientation)
CGAL_add_named_parameter(maximum_overlaps_t, maximum_overlaps, maximum_overlaps)
CGAL_add_named_parameter(pins_t, pins, pins)
CGAL_add_named_parameter(conformal_weight_t, conformal_weight, conformal_weight)
CGAL_add_named_parameter(maximum_iterations_t, maximum_iterations, maximum_iterations)
CGAL_add_named_parameter(tolerance_t, tolerance, tolerance)
CGAL_add_named_parameter(iteration_callback_t, iteration_callback, iteration_callback)
CGAL_add_named_parameter(angle_weights_t, angle_weights, angle_weights)
CGAL_add_named_parameter(corner_angle_map_t, corner_angle_map, corner_angle_map)
CGAL_add_named_parameter(convex_border_t, convex_border, convex_border)
CGAL_add_named_parameter(keep_angles_positive_t, keep_angles_positive, keep_angles_positive)
CGAL_add_named_parameter(start_from_uv_t, start_from_uv, start_from_uv)
CGAL_add_named_parameter(gradient_tolerance_t, gradient_tolerance, gradient_tolerance)
CGAL_add_named_parameter(prevent_border_overlaps_t, prevent_border_overlaps, prevent_border_overlaps)
CGAL_add_named_parameter(optimizer_t, optimizer, optimizer)
CGAL_add_named_parameter(multiresolution_t, multiresolution, multiresolution)
// the options of IO::write_uv_svg()
CGAL_add_named_parameter(face_value_map_t, face_value_map, face_value_map)
CGAL_add_named_parameter(marked_faces_t, marked_faces, marked_faces)
CGAL_add_named_parameter(svg_size_t, svg_size, svg_size)
CGAL_add_named_parameter(svg_title_t, svg_title, svg_title)
CGAL_add_named_parameter(value_name_t, value_name, value_name)
CGAL_add_named_parameter(ideal_value_t, ideal_value, ideal_value)
CGAL_add_named_parameter(high_value_t, high_value, high_value)
CGAL_add_named_parameter(high_quantile_t, high_quantile, high_quantile)
CGAL_add_named_parameter(value_scale_t, value_scale, value_scale)
CGAL_add_named_parameter(marked_name_t, marked_name, marked_name)
CGAL_add_named_parameter(draw_interior_edges_t, draw_interior_edges, draw_interior_edges)
CGAL_add_named_parameter(interior_edges_face_limit_t, interior_edges_face_limit, interior_edges_face_limit)
