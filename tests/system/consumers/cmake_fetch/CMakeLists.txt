# Consumer: fixlight through FetchContent from a git repository (the
# commit FIXLIGHT_TAG of FIXLIGHT_GIT; tests/system/test_consumers.sh).
cmake_minimum_required(VERSION 3.14)
project(fixlight_consumer_fetch C)
include(FetchContent)
FetchContent_Declare(fixlight GIT_REPOSITORY ${FIXLIGHT_GIT} GIT_TAG ${FIXLIGHT_TAG})
FetchContent_MakeAvailable(fixlight)
add_executable(consumer ../consumer.c)
target_link_libraries(consumer PRIVATE fixlight::fixlight)
