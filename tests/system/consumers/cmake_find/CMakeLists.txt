# Consumer: an installed fixlight through find_package() (CMAKE_PREFIX_PATH
# names the install prefix; tests/system/test_consumers.sh), in C and in C++.
cmake_minimum_required(VERSION 3.13)
project(fixlight_consumer_find C CXX)
find_package(fixlight 0.2 REQUIRED)
add_executable(consumer ../consumer.c)
target_link_libraries(consumer PRIVATE fixlight::fixlight)
add_executable(consumer_cxx ../consumer_cxx.cpp)
set_target_properties(consumer_cxx PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(consumer_cxx PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(consumer_cxx PRIVATE fixlight::fixlight)
