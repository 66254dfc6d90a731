# platefit_core: the geometry and planning layers (no GL, no window).
platefit_sources(core_sources src/geometry src/planning)
add_library(platefit_core STATIC ${core_sources})
target_include_directories(platefit_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_include_directories(platefit_core SYSTEM PUBLIC ${GDCM_INCLUDE_DIRS})
target_compile_options(platefit_core PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_core PUBLIC glm::glm tinyobjloader::tinyobjloader embree
                      nlohmann_json::nlohmann_json ZLIB::ZLIB gdcmMSFF Threads::Threads)
file(GLOB ring_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rings/*.obj ${CMAKE_SOURCE_DIR}/rings/*.json)
platefit_embed(platefit_core rings ${ring_files})

add_subdirectory(render)

# platefit_cli: the headless subcommands.
platefit_sources(cli_sources src/cli)
add_library(platefit_cli STATIC ${cli_sources})
target_compile_options(platefit_cli PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_cli PUBLIC platefit_core)

add_executable(platefit main.cpp)
target_compile_options(platefit PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit PRIVATE platefit_cli)
