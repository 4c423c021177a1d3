# Consumer: fixlight through add_subdirectory() (tests/system/test_consumers.sh).
cmake_minimum_required(VERSION 3.13)
project(fixlight_consumer_subdir C)
add_subdirectory(${FIXLIGHT_SOURCE} fixlight)
add_executable(consumer ../consumer.c)
target_link_libraries(consumer PRIVATE fixlight::fixlight)
