# Embeds text files (shaders, ring meshes, the plate catalog) into the binary so the
# program never looks for them at run time. platefit_embed(target NAME files...)
# writes a source defining platefit::embedded::NAME(key) -> std::string_view, where
# key is the file name ("bone.frag"); an unknown key gives an empty view.
function(platefit_embed target name)
  set(out_cpp ${CMAKE_BINARY_DIR}/embedded/${name}.cpp)
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNAME=${name} "-DFILES=${ARGN}"
            -P ${CMAKE_SOURCE_DIR}/cmake/write_embedded.cmake
    VERBATIM
    DEPENDS ${ARGN} ${CMAKE_SOURCE_DIR}/cmake/write_embedded.cmake
    COMMENT "Embedding ${name}")
  target_sources(${target} PRIVATE ${out_cpp})
endfunction()
