# `cmake --install` of the core: its static libraries, public headers and shipped configuration,
# with exported targets and a package config, so that another project does
#   find_package(slopenav REQUIRED)
#   target_link_libraries(app PRIVATE slopenav::nav)
# and reads the default configuration from ${slopenav_CONFIG_DIR}.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SLOPENAV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/slopenav)
set(SLOPENAV_INSTALL_CONFIGDIR ${CMAKE_INSTALL_DATADIR}/slopenav/config)

set(_slopenav_exported map_query)
foreach(module IN LISTS SLOPENAV_CORE_MODULES)
  list(APPEND _slopenav_exported ${module})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/mapping/query/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

foreach(name IN LISTS _slopenav_exported)
  # Exported as slopenav::<name>, the same name the build tree's alias has.
  set_target_properties(slopenav_${name} PROPERTIES EXPORT_NAME ${name})
  get_target_property(_type slopenav_${name} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(slopenav_${name} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  else()
    target_include_directories(slopenav_${name} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  endif()
  install(TARGETS slopenav_${name} EXPORT slopenavTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endforeach()
install(EXPORT slopenavTargets NAMESPACE slopenav:: DESTINATION ${SLOPENAV_INSTALL_CMAKEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${SLOPENAV_INSTALL_CONFIGDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/slopenavConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/slopenavConfig.cmake
                              INSTALL_DESTINATION ${SLOPENAV_INSTALL_CMAKEDIR}
                              PATH_VARS SLOPENAV_INSTALL_CONFIGDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slopenavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slopenavConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/slopenavConfigVersion.cmake
        DESTINATION ${SLOPENAV_INSTALL_CMAKEDIR})
