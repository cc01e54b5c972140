# Debian's libtrilinos-kokkos-dev exports Kokkos::kokkos with /usr/include as its include
# directory while the headers live in /usr/include/trilinos; its Kokkos_INCLUDE_DIRS is
# right. Add that directory to a consumer target when the imported one lacks the headers.
# On crosswind's own (exported) target the directory is a build-time usage requirement
# only: the installed crosswindConfig.cmake calls this again with the consumer's Kokkos,
# so no path of the build machine's Kokkos is written into the installed targets file.
function(crosswind_fix_kokkos_includes target)
  if(Kokkos_INCLUDE_DIRS)
    get_target_property(imported ${target} IMPORTED)
    foreach(dir IN LISTS Kokkos_INCLUDE_DIRS)
      if(EXISTS "${dir}/Kokkos_Core.hpp")
        if(imported)
          target_include_directories(${target} SYSTEM INTERFACE "${dir}")
        else()
          target_include_directories(${target} SYSTEM INTERFACE "$<BUILD_INTERFACE:${dir}>")
        endif()
      endif()
    endforeach()
  endif()
endfunction()
