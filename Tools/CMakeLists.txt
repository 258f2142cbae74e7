# Command-line tools: pillow-cli (the `pillow check` command), built into build/bin.
add_executable(pillow-cli pillow_cli.cpp)
target_link_libraries(pillow-cli PRIVATE PillowCore)
target_compile_options(pillow-cli PRIVATE -Wall -Wextra)
