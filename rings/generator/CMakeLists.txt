# platefit_ring_generator: writes the ring element OBJs of rings/ from the catalog.
add_executable(platefit_ring_generator ring_generator.cpp)
target_compile_options(platefit_ring_generator PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_ring_generator PRIVATE platefit_planning)
