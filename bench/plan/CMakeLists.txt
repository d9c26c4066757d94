# `slopenav bench plan`: the frontend (path search, corridor) and the backend (QP) timings.
foreach(part frontend qp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
