# Developer tools that are not shipped: generators for files the project commits.
add_subdirectory(libgen)
