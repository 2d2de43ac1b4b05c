add_subdirectory(testing)
add_subdirectory(integration)
add_subdirectory(deploy)
