# Run by the build (cmake -P, see version.cmake): writes OUT, the definition of
# platefit::platefitVersion(). VERSION is the project's; GIT (may be empty) the
# git program. The commit is added only when SOURCE_DIR is itself the top of a
# git checkout (a source tarball unpacked inside some other repository is not
# that repository's commit); "-dirty" says tracked files were changed.
set(text "${VERSION}")
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --show-toplevel
                  OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE found)
  if(found EQUAL 0)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${SOURCE_DIR}" source)
    if(top STREQUAL source)
      # --exclude '*': the commit alone, never a tag's name (the version is VERSION).
      execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} describe --always --dirty --abbrev=7 --exclude=*
                      OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                      RESULT_VARIABLE described)
      if(described EQUAL 0 AND commit)
        string(APPEND text " (git ${commit})")
      endif()
    endif()
  endif()
endif()
set(source_text "// Written by cmake/write_version.cmake at build time; not in the repository.
#include \"core/version.h\"

namespace platefit {

std::string_view platefitVersion() { return \"${text}\"; }

} // namespace platefit
")
set(old_text "")
if(EXISTS ${OUT})
  file(READ ${OUT} old_text)
endif()
if(NOT old_text STREQUAL source_text)
  file(WRITE ${OUT} "${source_text}")
endif()
