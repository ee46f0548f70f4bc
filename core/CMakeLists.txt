# The planning library and its companions, one folder a concept:
#   include/mirsplan/  the public headers (installed; <mirsplan/...>)
#   geometry/          vectors, boxes, hulls, the probe, the scene, its broad phase
#   narrow_phase/      GJK, EPA and their polytopes, clearance, the exact reference depth
#   engines/           penetration-depth engines behind one interface (own exact, libccd)
#   cost/              Bézier trajectory, cost of a pose and of a path, the objective
#   fidelity/          the model's depths beside the probe's distance to the true surfaces
#   optimizers/        multistart (default), Nelder-Mead, CMA-ES, NLopt, projected gradient
#   planner/           plan() and evaluate(): request -> optimiser -> result
#   decomposition/     organ meshes -> convex parts, with excess and coverage measured
#   import/            mesh and NIfTI files -> TriangleMesh, Labelmap (its own target:
#                      nifticlib and zlib stay out of the core)
#   synthetic/         the synthetic abdomen generator (its own target)
#   tissue/            the tissue check: mass-spring lattices in Bullet (its own target)
#   thread_pool/       a TaskRunner with threads (its own target: the core has none)
# The core has no JSON, no HTTP, no logging, no threads: value types in, value
# types out. Private headers are included relative to this folder
# ("narrow_phase/gjk.h") and are reachable only from the core's own targets
# and its unit tests.

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/mirsplan/version.h @ONLY)

add_library(mirsplan_core
  geometry/geometry.cpp
  geometry/convex_hull.cpp
  geometry/mesh.cpp
  geometry/labelmap.cpp
  geometry/broad_phase.cpp
  geometry/probe.cpp
  geometry/probe_distance.cpp
  geometry/swept_volume.cpp
  geometry/scene.cpp
  geometry/surface_sampling.cpp
  geometry/surface_distance.cpp
  decomposition/column_grid.cpp
  decomposition/part_hull.cpp
  decomposition/cell_points.cpp
  decomposition/cell_parts.cpp
  decomposition/decompose.cpp
  decomposition/decompose_tube.cpp
  decomposition/hull_columns.cpp
  decomposition/tube_nodes.cpp
  decomposition/tube_part.cpp
  decomposition/voxel_solid.cpp
  narrow_phase/gjk_simplex.cpp
  narrow_phase/epa_polytope.cpp
  narrow_phase/clearance.cpp
  narrow_phase/reference_depth.cpp
  engines/penetration.cpp
  engines/engine_exact.cpp
  engines/engine_ccd.cpp
  engines/engine_reference.cpp
  cost/bezier.cpp
  cost/cost.cpp
  cost/objective.cpp
  fidelity/body_distance.cpp
  fidelity/fidelity.cpp
  optimizers/optimizer.cpp
  optimizers/multistart.cpp
  optimizers/nelder_mead.cpp
  optimizers/projected_gradient.cpp
  optimizers/cmaes.cpp
  optimizers/nlopt_optimizer.cpp
  planner/planner.cpp
  planner/port_search.cpp)
add_library(mirsplan::core ALIAS mirsplan_core)
set_target_properties(mirsplan_core PROPERTIES EXPORT_NAME core OUTPUT_NAME mirsplan_core)
target_include_directories(mirsplan_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(mirsplan_core PUBLIC cxx_std_17)
# Eigen is in the public headers (Vec3, Box); libccd, qhull and NLopt are not.
target_link_libraries(mirsplan_core PUBLIC Eigen3::Eigen PRIVATE ccd Qhull::qhull_r NLopt::nlopt)

# The anatomy-file readers (anatomy_files.h): the project's own for STL, OBJ
# and PLY, nifticlib and zlib for NIfTI, none of them in a public header.
add_library(mirsplan_import
  import/gzip.cpp
  import/mesh_reader.cpp
  import/nifti_reader.cpp
  import/nifti_voxels.cpp
  import/obj_reader.cpp
  import/ply_reader.cpp
  import/space_note.cpp
  import/stl_reader.cpp)
add_library(mirsplan::import ALIAS mirsplan_import)
set_target_properties(mirsplan_import PROPERTIES EXPORT_NAME import)
target_include_directories(mirsplan_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${NIFTI_INCLUDE_DIR})
target_link_libraries(mirsplan_import PUBLIC mirsplan_core
                      PRIVATE ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB)

add_library(mirsplan_synthetic
  synthetic/portable_random.cpp
  synthetic/lobe.cpp
  synthetic/anatomy.cpp
  synthetic/generic_organs.cpp
  synthetic/approach.cpp
  synthetic/clutter.cpp
  synthetic/synthetic_scene.cpp)
add_library(mirsplan::synthetic ALIAS mirsplan_synthetic)
set_target_properties(mirsplan_synthetic PROPERTIES EXPORT_NAME synthetic)
target_include_directories(mirsplan_synthetic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mirsplan_synthetic PUBLIC mirsplan_core)

# The tissue check (tissue/simulate.h): mass-spring lattices relaxed in Bullet's
# deformable world. Its own target: Bullet (double precision) stays out of
# the core, and only what simulates links it.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(mirsplan_tissue
  tissue/mass_spring.cpp
  tissue/part_lattice.cpp
  tissue/simulate.cpp)
add_library(mirsplan::tissue ALIAS mirsplan_tissue)
set_target_properties(mirsplan_tissue PROPERTIES EXPORT_NAME tissue)
target_include_directories(mirsplan_tissue PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mirsplan_tissue PUBLIC mirsplan_core PRIVATE PkgConfig::BULLET Qhull::qhull_r)

add_library(mirsplan_thread_pool thread_pool/thread_pool.cpp)
add_library(mirsplan::thread_pool ALIAS mirsplan_thread_pool)
set_target_properties(mirsplan_thread_pool PROPERTIES EXPORT_NAME thread_pool)
target_link_libraries(mirsplan_thread_pool PUBLIC mirsplan_core PRIVATE Threads::Threads)
