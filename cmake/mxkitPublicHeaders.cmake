# Which of libmxkit's headers are installed: the public headers and every header they include, transitively,
# and nothing else (rule internals, evaluator and reader details stay in the source tree).
#
# MXKIT_PUBLIC_HEADERS (a cache list, paths relative to lib/, e.g. "mxkit/mxkit.h;mxkit/lint.h") names the
# public headers. Left empty, they are the API's headers (docs/api.md): mxkit/libraries.h, one header per
# capability, mxkit/{lint,eval,bake,flatten,diff}.h, and the umbrella mxkit/mxkit.h.
# tests/cli/test_install.sh checks the installed list and compiles each installed header alone.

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

# mxkit_public_header_roots(<out-var>): MXKIT_PUBLIC_HEADERS, or the API's headers.
function(mxkit_public_header_roots out)
  if(MXKIT_PUBLIC_HEADERS)
    set(${out} ${MXKIT_PUBLIC_HEADERS} PARENT_SCOPE)
    return()
  endif()
  set(roots)
  foreach(header mxkit libraries lint eval bake flatten diff)
    list(APPEND roots mxkit/${header}.h)
  endforeach()
  set(${out} ${roots} PARENT_SCOPE)
endfunction()
