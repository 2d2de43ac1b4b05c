add_subdirectory(testing)
if(PLACEGRAPH_BUILD_TESTS)
  add_subdirectory(integration)
endif()
