# platefit_render: OpenGL 3.3 core drawing into whatever context is current
# (camera, GPU meshes, the scene, offscreen targets). No window, no UI.
platefit_sources(render_sources src/render)
add_library(platefit_render STATIC ${render_sources})
target_compile_options(platefit_render PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_render PUBLIC platefit_core platefit_glad)
# Debian's libstb.so already holds stb_image_write's implementation.
target_link_libraries(platefit_render PRIVATE stb)
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag)
platefit_embed(platefit_render shaders ${shader_files})
