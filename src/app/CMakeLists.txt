# platefit_app: the viewer window (GLFW + Dear ImGui), its input and the implant worker.
platefit_sources(app_sources src/app)
add_library(platefit_app STATIC ${app_sources})
target_compile_options(platefit_app PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_app PUBLIC platefit_render platefit_core platefit_imgui glfw Threads::Threads)
# GL comes from glad; GLFW must not include the system's gl.h.
target_compile_definitions(platefit_app PRIVATE GLFW_INCLUDE_NONE)
