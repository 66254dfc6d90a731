# One library per layer (DESIGN.md, "Layers"). Each sees the headers of, and
# links, only its own layer and the layers above it: a layer's include root
# (build/layers/<layer>) holds just a link to its own folder, so an #include
# across a forbidden boundary fails to build.
function(platefit_layer target layer)
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  if(NOT EXISTS ${root}/${layer})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/${layer} SYMBOLIC)
  endif()
  platefit_sources(sources src/${layer})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${root})
  target_compile_options(${target} PRIVATE ${PLATEFIT_WARNINGS})
endfunction()

# geometry: meshes, mesh and volume files, isosurfaces (GLM, tinyobjloader, zlib, GDCM).
platefit_layer(platefit_geometry geometry)
target_include_directories(platefit_geometry SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(platefit_geometry PUBLIC glm::glm Threads::Threads
                      PRIVATE tinyobjloader::tinyobjloader ZLIB::ZLIB gdcmMSFF)

# planning: the bone, the catalog, baselines, implants, plans (Embree, nlohmann-json).
platefit_layer(platefit_planning planning)
target_link_libraries(platefit_planning PUBLIC platefit_geometry embree nlohmann_json::nlohmann_json)
file(GLOB ring_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rings/*.obj ${CMAKE_SOURCE_DIR}/rings/*.json)
platefit_embed(platefit_planning rings ${ring_files})

# render: OpenGL 3.3 core into whatever context is current; no window, no UI.
platefit_layer(platefit_render render)
target_link_libraries(platefit_render PUBLIC platefit_planning platefit_glad)
# Debian's libstb.so already holds stb_image_write's implementation; meshoptimizer
# prepares meshes for drawing (vertex-cache order, the moving view's proxy).
target_link_libraries(platefit_render PRIVATE stb meshoptimizer::meshoptimizer)
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag)
platefit_embed(platefit_render shaders ${shader_files})

# cli: the headless subcommands.
platefit_layer(platefit_cli cli)
target_link_libraries(platefit_cli PUBLIC platefit_planning)

# app: the viewer window (GLFW + Dear ImGui), its input and its workers.
platefit_layer(platefit_app app)
target_link_libraries(platefit_app PUBLIC platefit_render platefit_imgui glfw Threads::Threads)
# GL comes from glad; GLFW must not include the system's gl.h.
target_compile_definitions(platefit_app PRIVATE GLFW_INCLUDE_NONE)

# report: the surgeon's report of a plan (Markdown, a picture of each plate). A
# headless subcommand that draws: it uses cli (options, messages) and render,
# with an EGL context of its own; main adds it to the CLI's subcommand table.
platefit_layer(platefit_report report)
target_link_libraries(platefit_report PUBLIC platefit_cli platefit_render PRIVATE PkgConfig::EGL)
target_compile_definitions(platefit_report PRIVATE PLATEFIT_VERSION="${PROJECT_VERSION}")

add_executable(platefit main.cpp)
target_compile_options(platefit PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit PRIVATE platefit_cli platefit_report platefit_app)
