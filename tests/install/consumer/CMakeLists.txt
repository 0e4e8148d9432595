# No CMAKE_CXX_STANDARD here on purpose: the package's targets require C++20.
cmake_minimum_required(VERSION 3.25)
project(ThirdEyeConsumer LANGUAGES CXX)
find_package(ThirdEye 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE thirdeye::thirdeye)
