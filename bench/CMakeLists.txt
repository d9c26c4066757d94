# One benchmark library per subject (bench/<subject>/), each providing the `slopenav bench
# <subject>` subcommand. (While they are being written, a subject without a CMakeLists is skipped.)
foreach(subject sim map plan lio)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subject}/CMakeLists.txt)
    add_subdirectory(${subject})
  endif()
endforeach()
