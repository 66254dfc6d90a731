# One library per room (docs/architecture.md). A room sees the public headers
# of the rooms it links, and its own internal ones:
# - its public include root (build/rooms/<room>/) holds a link to each header
#   directly in its folder, so an #include of a room it does not link, or of
#   another room's detail/ header, fails to build;
# - its private include root (build/rooms-private/<room>/) links its whole
#   folder, detail/ included, for its own sources (and the tests).
# platefit_room(<target> <folder> [PARTS <sub-folder>...]): PARTS are
# sub-folders of the same library (each with public headers and detail/).
function(platefit_room target folder)
  cmake_parse_arguments(PARSE_ARGV 2 room "" "" "PARTS")
  string(REPLACE "/" "_" key ${folder})
  set(public_root ${CMAKE_BINARY_DIR}/rooms/${key})
  set(private_root ${CMAKE_BINARY_DIR}/rooms-private/${key})
  file(REMOVE_RECURSE ${public_root})
  get_filename_component(parent ${folder} DIRECTORY)
  if(NOT EXISTS ${private_root}/${folder})
    file(MAKE_DIRECTORY ${private_root}/${parent})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${private_root}/${folder} SYMBOLIC)
  endif()
  set(sources)
  foreach(part IN ITEMS . ${room_PARTS})
    set(dir ${folder}/${part})
    file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.h)
    file(MAKE_DIRECTORY ${public_root}/${dir})
    foreach(header IN LISTS headers)
      get_filename_component(name ${header} NAME)
      file(CREATE_LINK ${header} ${public_root}/${dir}/${name} SYMBOLIC)
    endforeach()
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${public_root} PRIVATE ${private_root})
  target_compile_options(${target} PRIVATE ${PLATEFIT_WARNINGS})
  set_property(GLOBAL APPEND PROPERTY platefit_private_roots ${private_root})
endfunction()

# core: errors as values, limits, guarded file reads and atomic writes, thread
# helpers, the stopwatch, text helpers, the version. No geometry.
platefit_room(platefit_core core)
target_link_libraries(platefit_core PUBLIC Threads::Threads)
platefit_version_source(platefit_core)

# mesh: TriMesh, welding, topology, subdivision, STL and OBJ (GLM, tinyobjloader).
platefit_room(platefit_mesh mesh)
target_link_libraries(platefit_mesh PUBLIC platefit_core glm::glm PRIVATE tinyobjloader::tinyobjloader)

# volume: CT volumes, their five readers, the isosurface (zlib, GDCM).
platefit_room(platefit_volume volume)
target_include_directories(platefit_volume SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(platefit_volume PUBLIC platefit_mesh PRIVATE ZLIB::ZLIB gdcmMSFF)

# planning's rooms, in their order (each links only those before it):
# bone < fragments; bone, catalog < plate < fit < plan (which names fragments) < fracture < pipeline < template.
# bone: the surface and its BVH (the only user of Embree), the bone's hash, picks.
platefit_room(platefit_bone planning/bone)
target_link_libraries(platefit_bone PUBLIC platefit_volume PRIVATE embree)

# fragments: the bone's pieces, their poses, the mirror plane and the
# registration of a fragment onto the mirrored other side (Eigen, private).
platefit_room(platefit_fragments planning/fragments)
target_link_libraries(platefit_fragments PUBLIC platefit_bone PRIVATE Eigen3::Eigen)

# catalog: plates, rings and system settings (nlohmann-json; rings/ embedded).
platefit_room(platefit_catalog planning/catalog)
target_link_libraries(platefit_catalog PUBLIC platefit_mesh PRIVATE nlohmann_json::nlohmann_json)
file(GLOB ring_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rings/*.obj ${CMAKE_SOURCE_DIR}/rings/*.json)
platefit_embed(platefit_catalog rings ${ring_files})

# plate: the path on the bone, the centreline, the chain of rings and bars, the
# implant and its invariants; lines traced on the bone.
platefit_room(platefit_plate planning/plate)
target_link_libraries(platefit_plate PUBLIC platefit_bone platefit_catalog)

# fit: gaps, spans, bends, screws, the verdict; holes on each side of a line.
platefit_room(platefit_fit planning/fit)
target_link_libraries(platefit_fit PUBLIC platefit_plate)

# plan: the plan file and its frame (nlohmann-json).
platefit_room(platefit_plan planning/plan)
target_link_libraries(platefit_plan PUBLIC platefit_plate platefit_fragments nlohmann_json::nlohmann_json)

# fracture: the plan's lines on the bone, plates across them.
platefit_room(platefit_fracture planning/fracture)
target_link_libraries(platefit_fracture PUBLIC platefit_plan platefit_fit)

# pipeline: building plates (in order, in parallel), export, report data.
platefit_room(platefit_pipeline planning/pipeline)
target_link_libraries(platefit_pipeline PUBLIC platefit_fracture)

# template: bending templates, the bone under a plan's plates closed into solids.
platefit_room(platefit_template planning/template)
target_link_libraries(platefit_template PUBLIC platefit_pipeline)

# What the layers above planning link: all of planning.
add_library(platefit_planning INTERFACE)
target_link_libraries(platefit_planning INTERFACE platefit_template)

# render: OpenGL 3.3 core into whatever context is current; no window, no UI.
platefit_room(platefit_render render)
target_link_libraries(platefit_render PUBLIC platefit_planning platefit_glad)
# Debian's libstb.so already holds stb_image_write's implementation; meshoptimizer
# prepares meshes for drawing (vertex-cache order, the moving view's proxy).
target_link_libraries(platefit_render PRIVATE stb meshoptimizer::meshoptimizer)
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag)
platefit_embed(platefit_render shaders ${shader_files})

# cli: the headless subcommands; bench/ holds the benchmarks.
platefit_room(platefit_cli cli PARTS bench)
target_link_libraries(platefit_cli PUBLIC platefit_planning)

# app/model: what the viewer works on, without a window: the plan being edited,
# its undo history, the autosave, the workers (plates, a volume's surfaces).
platefit_room(platefit_app_model app/model)
target_link_libraries(platefit_app_model PUBLIC platefit_planning Threads::Threads)

# app/window: the viewer window (GLFW + Dear ImGui): the frame loop, its tools
# (input, panels, prompts) and the drawing of the model.
platefit_room(platefit_app app/window)
target_link_libraries(platefit_app PUBLIC platefit_app_model platefit_render platefit_imgui glfw Threads::Threads)
# GL comes from glad; GLFW must not include the system's gl.h.
target_compile_definitions(platefit_app PRIVATE GLFW_INCLUDE_NONE)
# The sample skull, found relative to the program wherever it is installed
# (app/window/detail/sample_volume.h); empty paths when there is no sample.
set(sample_installed "")
set(sample_in_build "")
if(PLATEFIT_SAMPLE_VOLUME)
  get_filename_component(sample_name ${PLATEFIT_SAMPLE_VOLUME} NAME)
  file(RELATIVE_PATH sample_installed /${CMAKE_INSTALL_BINDIR} /${PLATEFIT_SAMPLE_INSTALL_DIR}/${sample_name})
  file(RELATIVE_PATH sample_in_build ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PLATEFIT_SAMPLE_VOLUME})
endif()
target_compile_definitions(platefit_app PRIVATE PLATEFIT_SAMPLE_INSTALLED="${sample_installed}"
                           PLATEFIT_SAMPLE_IN_BUILD="${sample_in_build}")

# report: the surgeon's report of a plan (Markdown, a picture of each plate). A
# headless subcommand that draws: it uses cli (options, messages) and render,
# with an EGL context of its own; main adds it to the CLI's subcommand table.
platefit_room(platefit_report report)
target_link_libraries(platefit_report PUBLIC platefit_cli platefit_render PRIVATE PkgConfig::EGL)

add_executable(platefit main.cpp)
target_compile_options(platefit PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit PRIVATE platefit_cli platefit_report platefit_app)
