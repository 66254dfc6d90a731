# The rooms' walls (docs/architecture.md): for each probe, a one-line source
# compiled as a source of one room (its include roots, public and private).
# A forbidden include must fail to build with the header not found; an
# allowed one must build, so the check itself is known to work.
# platefit_probe(<name> <room target> <room folder> <header> ALLOWED|FORBIDDEN)
set(platefit_probes)
function(platefit_probe name room folder header expectation)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  string(REPLACE "/" "_" key ${folder})
  target_include_directories(${name} PRIVATE ${CMAKE_BINARY_DIR}/rooms-private/${key})
  target_link_libraries(${name} PRIVATE ${room})
  set(platefit_probes ${platefit_probes} "${name}|${header}|${expectation}" PARENT_SCOPE)
endfunction()

platefit_probe(probe_core_sees_no_mesh platefit_core core mesh/tri_mesh.h FORBIDDEN)
platefit_probe(probe_mesh_sees_no_volume platefit_mesh mesh volume/volume.h FORBIDDEN)
platefit_probe(probe_fragments_see_no_plate platefit_fragments planning/fragments planning/plate/implant.h FORBIDDEN)
platefit_probe(probe_plan_sees_no_fragment_detail platefit_plan planning/plan planning/fragments/detail/surface_icp.h FORBIDDEN)
platefit_probe(probe_plan_sees_the_fragments platefit_plan planning/plan planning/fragments/fragment_poses.h ALLOWED)
platefit_probe(probe_catalog_sees_no_bone platefit_catalog planning/catalog planning/bone/surface.h FORBIDDEN)
platefit_probe(probe_bone_sees_no_path platefit_bone planning/bone planning/plate/baseline.h FORBIDDEN)
platefit_probe(probe_plate_sees_no_fit platefit_plate planning/plate planning/fit/plate_fit.h FORBIDDEN)
platefit_probe(probe_fit_sees_no_fracture platefit_fit planning/fit planning/fracture/fracture_plates.h FORBIDDEN)
platefit_probe(probe_plan_sees_no_pipeline platefit_plan planning/plan planning/pipeline/plate_pipeline.h FORBIDDEN)
platefit_probe(probe_pipeline_sees_no_template platefit_pipeline planning/pipeline planning/template/bending_template.h FORBIDDEN)
platefit_probe(probe_render_sees_no_detail platefit_render render planning/plate/detail/plate_chain.h FORBIDDEN)
platefit_probe(probe_cli_sees_no_render platefit_cli cli render/camera.h FORBIDDEN)
platefit_probe(probe_fit_sees_the_plate platefit_fit planning/fit planning/plate/implant.h ALLOWED)
platefit_probe(probe_fracture_sees_the_fit platefit_fracture planning/fracture planning/fit/plate_fit.h ALLOWED)
platefit_probe(probe_plate_sees_its_detail platefit_plate planning/plate planning/plate/detail/plate_chain.h ALLOWED)

add_test(NAME room_boundaries
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DPROBES=${platefit_probes}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_probes.cmake)
# It builds in the build tree: never beside another test that might.
set_tests_properties(room_boundaries PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
