add_executable(obscura-render main.cpp)
target_link_libraries(obscura-render PRIVATE obscura_engine CLI11::CLI11)
