foreach(module IN LISTS SLOPENAV_MODULES)
  add_subdirectory(${module})
endforeach()
# The installed core, used from a project of its own.
add_subdirectory(install)
