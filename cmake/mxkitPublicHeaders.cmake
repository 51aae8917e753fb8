# Which of libmxkit's headers are installed: the public headers and every header they include, transitively,
# and nothing else (rule internals, evaluator and reader details stay in the source tree).
#
# MXKIT_PUBLIC_HEADERS (a cache list, paths relative to lib/, e.g. "mxkit/mxkit.h;mxkit/lint.h") names the
# public headers. Left empty, it is derived: the facade headers that exist among mxkit/mxkit.h and
# mxkit/{lint,eval,bake,flatten,diff}.h; while there are none, the headers the tools in apps/ include (the
# API the shipped tools are written against). tests/cli/test_install.sh compiles each installed header alone.

set(MXKIT_PUBLIC_HEADERS "" CACHE STRING
    "Public headers of libmxkit (relative to lib/); installed with what they include. Empty: derived")

# mxkit_header_closure(<out-var> <include-root> <header>...): the headers, relative to <include-root>, and
# every "mxkit/..." header they include, transitively; headers not under <include-root> (version.h, which
# is generated) are left out. The files read become configure dependencies, so a changed include re-derives.
function(mxkit_header_closure out root)
  set(pending ${ARGN})
  set(seen)
  while(pending)
    list(POP_FRONT pending header)
    if(header IN_LIST seen OR NOT EXISTS ${root}/${header})
      continue()
    endif()
    list(APPEND seen ${header})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${root}/${header})
    file(STRINGS ${root}/${header} includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"mxkit/[^\"]+\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"(mxkit/[^\"]+)\".*$" "\\1" included "${line}")
      list(APPEND pending ${included})
    endforeach()
  endwhile()
  list(SORT seen)
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# mxkit_public_header_roots(<out-var>): MXKIT_PUBLIC_HEADERS, or the derived list described above.
function(mxkit_public_header_roots out)
  if(MXKIT_PUBLIC_HEADERS)
    set(${out} ${MXKIT_PUBLIC_HEADERS} PARENT_SCOPE)
    return()
  endif()
  set(roots)
  foreach(facade mxkit lint eval bake flatten diff)
    if(EXISTS ${PROJECT_SOURCE_DIR}/lib/mxkit/${facade}.h)
      list(APPEND roots mxkit/${facade}.h)
    endif()
  endforeach()
  if(NOT roots)
    file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.h)
    foreach(source IN LISTS app_sources)
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
      file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"mxkit/[^\"]+\"")
      foreach(line IN LISTS includes)
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"(mxkit/[^\"]+)\".*$" "\\1" included "${line}")
        list(APPEND roots ${included})
      endforeach()
    endforeach()
  endif()
  list(REMOVE_DUPLICATES roots)
  set(${out} ${roots} PARENT_SCOPE)
endfunction()
