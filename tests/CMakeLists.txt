foreach(module IN LISTS SLOPENAV_MODULES)
  add_subdirectory(${module})
endforeach()
